#pragma once
// Everything the controller remembers between ticks: a plain value, so a session can be
// snapshotted, compared and restored (replay starts from a recorded state).
#include <array>

#include "bodyfollow/core/channel_modes.hpp"
#include "bodyfollow/core/commands.hpp"
#include "bodyfollow/core/geometry.hpp"
#include "bodyfollow/core/press_events.hpp"
#include "bodyfollow/core/threshold.hpp"

namespace bodyfollow::core {

// One arm's clutch (Algorithm 1, lines 6-12) and its eq. 4-5 hysteresis memory.
struct ArmClutchState {
  ArmMode mode = ArmMode::paused;
  bool latched = false;        // X_O_C_latched / X_B_EE_latched hold for the current activation
  Pose X_O_C_latched;          // controller pose when the clutch engaged
  Pose X_B_EE_latched;         // end-effector pose (measured) when the clutch engaged
  double torso_latched = 0.0;  // torso_lift_joint when the clutch engaged, m
  Pose X_B_EE_target;          // last target sent
  GripperCommand gripper = GripperCommand::open;
  double homing_started = 0.0;  // s
  bool grip = false;            // button levels of the last accepted tick (for edges)
  bool menu = false;
  bool trigger = false;
  ThresholdLatch x;  // eq. 5
  ThresholdLatch y;  // eq. 5
  ThresholdLatch z;  // eq. 4
  friend bool operator==(const ArmClutchState&, const ArmClutchState&) = default;
};

struct ControllerState {
  bool initialized = false;  // one tick accepted: the held targets below are real
  double t_previous = 0.0;   // s
  ChannelModes modes;
  HeadCommand head;           // last head target (and the low-pass filter's state)
  double torso_target = 0.0;  // m
  ThresholdLatch tilt;        // eq. 2
  ThresholdLatch pan;         // eq. 3
  std::array<ArmClutchState, kSideCount> arms;
  std::array<PadDirection, kSideCount> touchpad{};  // classified direction last tick
  friend bool operator==(const ControllerState&, const ControllerState&) = default;
};

}  // namespace bodyfollow::core
