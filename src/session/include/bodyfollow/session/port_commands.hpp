#pragma once
// What one tick sends to a RobotPort, built from the controller's commands and the arm IK.
#include <array>

#include "bodyfollow/core/commands.hpp"
#include "bodyfollow/core/robot_port.hpp"
#include "bodyfollow/kinematics/ik_result.hpp"

namespace bodyfollow::session {

// TIAGo's gripper: each finger 0 (closed) … 0.045 m (open), 16 N (tiago_facts.md).
inline constexpr double kFingerOpen = 0.045;
inline constexpr double kFingerClosed = 0.0;
inline constexpr double kFingerForce = 16.0;

struct PortCommands {
  core::JointTargets joints;
  core::BaseTwistCommand twist;
  core::GripperTargets grippers;
  friend bool operator==(const PortCommands&, const PortCommands&) = default;
};

// Arm joint targets of one tick: active -> the IK solution; homing -> one tick further along
// the straight joint-space line to the home joints, at the pace of the joint that needs
// longest (arms.home_speed; Session::update_arm_targets); paused -> `held` (the last targets sent).
struct ArmTargets {
  std::array<core::ArmJoints, core::kSideCount> q{};
};

// Fills `out` from the commands: head and torso position targets, arm targets, grippers and
// the base twist. Before the controller has accepted a tick (targets_valid false) every
// joint holds `measured` and the base gets a zero twist.
void build_port_commands(const core::Commands& commands, const ArmTargets& arms,
                         const core::JointStates& measured, PortCommands& out);

}  // namespace bodyfollow::session
