#pragma once
// Stage 3 rules on joint position targets: limits minus margin, velocity x dt, a per-tick
// maximum, and the singularity share of an arm's steps.
#include "bodyfollow/core/safety_config.hpp"
#include "bodyfollow/core/safety_report.hpp"

namespace bodyfollow::core {

// One joint's bounds for this tick.
struct JointBounds {
  double lower = 0.0;     // limit + margin
  double upper = 0.0;     // limit - margin
  double velocity = 0.0;  // rad/s or m/s
  double max_step = 0.0;  // per tick
};

// The next target from the last one sent (`previous`) toward `target`: clamped into
// [lower, upper], or, when `previous` is already outside, never further out than it; then the
// step cut to share * min(velocity * dt, max_step). Sets bit `bit` of the flags it applies.
[[nodiscard]] double limit_joint(const JointBounds& bounds, double previous, double target,
                                 double dt, double share, unsigned bit,
                                 JointLimitFlags& flags) noexcept;

// Singularity share of an arm's joint steps from the condition number at the measured joints
// and at the proposed ones: 1 up to slow_condition, falling linearly to 0 at halt_condition,
// 0 beyond or when not finite; 1 when the step lowers the condition number (leaving).
[[nodiscard]] double singularity_share(const SingularityConfig& config, double condition,
                                       double condition_target, SingularityReport& why) noexcept;

}  // namespace bodyfollow::core
