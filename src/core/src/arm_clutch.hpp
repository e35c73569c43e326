#pragma once
// One arm's clutch, homing and gripper (Algorithm 1, lines 6-12).
#include "bodyfollow/core/arm_config.hpp"
#include "bodyfollow/core/commands.hpp"
#include "bodyfollow/core/controller_state.hpp"
#include "bodyfollow/core/explanation.hpp"
#include "bodyfollow/core/operator_input.hpp"
#include "bodyfollow/core/robot_state.hpp"

namespace bodyfollow::core {

// Press edges of this tick (the controller derives them from the button levels).
struct ButtonEdges {
  bool grip = false;
  bool menu = false;
  bool trigger = false;
};

// Menu starts homing (it wins over a grip press in the same tick); grip toggles active /
// paused (and activates a homing arm); homing ends paused when home or timed out. While
// active and tracked the target is the latched end-effector pose moved by the controller's
// displacement since the latch; the latch is taken from the measured pose whenever the arm
// (re)activates or its controller regains tracking, so the target never jumps. A trigger
// press toggles the gripper while the arm is active.
void update_arm(const ArmConfig& config, const HandController& hand, const ButtonEdges& edges,
                const ArmMeasurement& measured, double torso, double t, ArmClutchState& state,
                ArmCommand& command, ArmExplanation& why) noexcept;

// The measured end-effector pose with its orientation normalised (start-up and latching).
[[nodiscard]] Pose normalized(const Pose& X) noexcept;

}  // namespace bodyfollow::core
