#include "manipulation_coupling.hpp"

namespace bodyfollow::core {
namespace {

Term boundary_term(Rule rule, Side arm, Boundary boundary, double s, double bound, double value) {
  Term term;
  term.rule = rule;
  term.arm = arm;
  term.boundary = boundary;
  term.signal = s;
  term.threshold = bound;
  term.value = value;
  return term;
}

}  // namespace

Term arm_height_term(const ManipulationCouplingConfig& region, Side arm, double z,
                     double torso_speed, ThresholdLatch& latch) noexcept {
  const double v =
      hysteretic_threshold(z, region.z_min, region.z_max, region.hysteresis, torso_speed, latch);
  if (v > 0.0) return boundary_term(Rule::eq4_arm_height, arm, Boundary::z_max, z, region.z_max, v);
  if (v < 0.0) return boundary_term(Rule::eq4_arm_height, arm, Boundary::z_min, z, region.z_min, v);
  // Idle: report the nearer bound.
  const bool upper_half = z >= 0.5 * (region.z_min + region.z_max);
  return boundary_term(Rule::eq4_arm_height, arm, Boundary::none, z,
                       upper_half ? region.z_max : region.z_min, 0.0);
}

std::array<Term, kReachBoundaries> arm_reach_terms(const ManipulationCouplingConfig& region,
                                                   Side arm, double x, double y, double speed,
                                                   ThresholdLatch& x_latch,
                                                   ThresholdLatch& y_latch) noexcept {
  const double vx =
      hysteretic_threshold(x, region.x_min, region.x_max, region.hysteresis, speed, x_latch);
  const double vy =
      hysteretic_threshold(y, region.y_min, region.y_max, region.hysteresis, speed, y_latch);
  constexpr Rule r = Rule::eq5_arm_reach;
  std::array<Term, kReachBoundaries> terms;
  terms[static_cast<std::size_t>(ReachIndex::x_max)] =
      boundary_term(r, arm, Boundary::x_max, x, region.x_max, vx > 0.0 ? vx : 0.0);
  terms[static_cast<std::size_t>(ReachIndex::x_min)] =
      boundary_term(r, arm, Boundary::x_min, x, region.x_min, vx < 0.0 ? vx : 0.0);
  terms[static_cast<std::size_t>(ReachIndex::y_max)] =
      boundary_term(r, arm, Boundary::y_max, y, region.y_max, vy > 0.0 ? vy : 0.0);
  terms[static_cast<std::size_t>(ReachIndex::y_min)] =
      boundary_term(r, arm, Boundary::y_min, y, region.y_min, vy < 0.0 ? vy : 0.0);
  return terms;
}

}  // namespace bodyfollow::core
