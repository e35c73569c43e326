#pragma once
// What the controller asks of the robot in one tick (transport-neutral plain values).
// Inverse kinematics runs after the controller, in another module: arms get end-effector
// targets here, not joint positions (except the joint-space home goal while homing).
#include <array>
#include <cstdint>

#include "bodyfollow/core/geometry.hpp"
#include "bodyfollow/core/robot_state.hpp"

namespace bodyfollow::core {

// Arm control state shown to the operator (paper, Sec. III-B: "control, pause, and home").
enum class ArmMode : std::uint8_t {
  paused = 0,  // the arm holds still: no IK, no new target
  active = 1,  // IK tracks X_B_EE_target
  homing = 2,  // the arm moves to q_home in joint space, then pauses
};

enum class GripperCommand : std::uint8_t { open = 0, closed = 1 };

struct HeadCommand {
  double pan = 0.0;   // head_1_joint target, rad
  double tilt = 0.0;  // head_2_joint target, rad (positive looks up)
  friend bool operator==(const HeadCommand&, const HeadCommand&) = default;
};

struct ArmCommand {
  ArmMode mode = ArmMode::paused;
  Pose X_B_EE_target;  // active: the IK target in base_footprint; otherwise the last target
  ArmJoints q_home{};  // homing: the joint-space goal (config arms.home)
  GripperCommand gripper = GripperCommand::open;
  friend bool operator==(const ArmCommand&, const ArmCommand&) = default;
};

// Torso: the rate T_z-dot (eq. 6) and the position it integrates to. A velocity-controlled
// torso uses `velocity`; a position-controlled one (TIAGo's trajectory controller) `position`.
// Baseline touchpad presses are steps: `position` jumps by the step and `velocity` stays 0.
struct TorsoCommand {
  double velocity = 0.0;  // m/s
  double position = 0.0;  // torso_lift_joint target, m
  friend bool operator==(const TorsoCommand&, const TorsoCommand&) = default;
};

// Base twist in base_footprint: vx forward, vy left, wz counter-clockwise seen from above.
struct BaseTwist {
  double vx = 0.0;  // m/s
  double vy = 0.0;  // m/s
  double wz = 0.0;  // rad/s
  friend bool operator==(const BaseTwist&, const BaseTwist&) = default;
};

struct Commands {
  // False until the controller has accepted one tick (it has nothing to hold before that):
  // the adapter then sends zero velocities and no position targets.
  bool targets_valid = false;
  HeadCommand head;
  std::array<ArmCommand, kSideCount> arms;  // indexed by Side
  TorsoCommand torso;
  BaseTwist base;
  friend bool operator==(const Commands&, const Commands&) = default;
};

}  // namespace bodyfollow::core
