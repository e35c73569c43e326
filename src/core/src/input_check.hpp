#pragma once
// Accept or reject one tick's inputs (the first problem found, in InputField order).
#include "bodyfollow/core/input_check_config.hpp"
#include "bodyfollow/core/operator_input.hpp"
#include "bodyfollow/core/robot_state.hpp"
#include "bodyfollow/core/step_status.hpp"

namespace bodyfollow::core {

struct InputVerdict {
  StepStatus status = StepStatus::ok;
  InputFault fault;
};

// has_previous / t_previous: the last accepted tick's time, for the monotonic-time rule.
// Poses of untracked devices are not checked (XR runtimes leave garbage in them).
[[nodiscard]] InputVerdict check_inputs(const InputCheckConfig& config, const OperatorInput& input,
                                        const RobotState& robot, double t, bool has_previous,
                                        double t_previous) noexcept;

}  // namespace bodyfollow::core
