#pragma once
// A robot that does exactly what the project's controller asks, for the participant's tests
// without the simulator: the torso at the controller's torso target, each active arm's end
// effector at its target (the base is the test's own).
#include "bodyfollow/core/controller.hpp"

namespace bodyfollow::eval {

inline void follow_commands(const core::StepResult& step, core::RobotState& robot) {
  robot.torso = step.commands.torso.position;
  for (const core::Side side : core::kSides) {
    const core::ArmCommand& arm = step.commands.arms[core::index(side)];
    if (arm.mode == core::ArmMode::active) robot.arms[core::index(side)].X_B_EE = arm.X_B_EE_target;
  }
}

}  // namespace bodyfollow::eval
