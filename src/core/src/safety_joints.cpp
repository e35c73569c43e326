#include "safety_joints.hpp"

#include <algorithm>
#include <cmath>

namespace bodyfollow::core {

double limit_joint(const JointBounds& b, double previous, double target, double dt, double share,
                   unsigned bit, JointLimitFlags& flags) noexcept {
  const auto mask = static_cast<std::uint16_t>(1u << bit);
  const double lower = std::min(b.lower, previous);
  const double upper = std::max(b.upper, previous);
  double q = std::clamp(target, lower, upper);
  if (q != target) flags.position |= mask;
  const double by_velocity = b.velocity * dt * share;
  const double by_step = b.max_step * share;
  const double max_step = std::min(by_velocity, by_step);
  const double step = q - previous;
  if (std::abs(step) > max_step) {
    q = previous + std::copysign(max_step, step);
    if (by_velocity <= by_step) {
      flags.velocity |= mask;
    } else {
      flags.step |= mask;
    }
  }
  return q;
}

double singularity_share(const SingularityConfig& config, double condition, double condition_target,
                         SingularityReport& why) noexcept {
  why.condition = condition;
  why.condition_target = condition_target;
  // Comparisons with NaN are false: an unknown condition number is not "leaving".
  why.leaving = std::isfinite(condition_target) && condition_target < condition;
  if (why.leaving) {
    why.scale = 1.0;
  } else if (!std::isfinite(condition) || condition >= config.halt_condition) {
    why.scale = 0.0;
  } else if (condition <= config.slow_condition) {
    why.scale = 1.0;
  } else {
    why.scale =
        (config.halt_condition - condition) / (config.halt_condition - config.slow_condition);
  }
  return why.scale;
}

}  // namespace bodyfollow::core
