#include "perception_coupling.hpp"

namespace bodyfollow::core {
namespace {

// A two-sided Gamma as an explanation term: which side fired and the threshold in force.
Term two_sided_term(Rule rule, double s, double lower, double upper, double band, double u,
                    double center, ThresholdLatch& latch) {
  Term term;
  term.rule = rule;
  term.signal = s;
  term.value = hysteretic_threshold(s, lower, upper, band, u, latch);
  if (term.value > 0.0) {
    term.boundary = Boundary::upper;
    term.threshold = upper;
  } else if (term.value < 0.0) {
    term.boundary = Boundary::lower;
    term.threshold = lower;
  } else {
    term.threshold = s >= center ? upper : lower;
  }
  return term;
}

}  // namespace

TiltThresholds tilt_thresholds(const PerceptionCouplingConfig& coupling,
                               const HeadConfig& head) noexcept {
  const double c = coupling.tilt_center;
  const double lambda = coupling.activation_ratio;
  return {c + lambda * (head.tilt_min - c), c + lambda * (head.tilt_max - c)};
}

Term head_tilt_term(const PerceptionCouplingConfig& coupling, const HeadConfig& head, double tilt,
                    double torso_speed, ThresholdLatch& latch) noexcept {
  const TiltThresholds tau = tilt_thresholds(coupling, head);
  return two_sided_term(Rule::eq2_head_tilt, tilt, tau.lower, tau.upper, coupling.tilt_hysteresis,
                        torso_speed, coupling.tilt_center, latch);
}

Term head_pan_term(const PerceptionCouplingConfig& coupling, const HeadConfig& head, double pan,
                   double rotation_speed, ThresholdLatch& latch) noexcept {
  const double lambda = coupling.activation_ratio;
  return two_sided_term(Rule::eq3_head_pan, pan, lambda * head.pan_min, lambda * head.pan_max,
                        coupling.pan_hysteresis, rotation_speed, 0.0, latch);
}

}  // namespace bodyfollow::core
