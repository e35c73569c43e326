#include "bodyfollow/session/port_commands.hpp"

#include "bodyfollow/session/robot_reader.hpp"

namespace bodyfollow::session {
namespace {

core::GripperTarget gripper(core::GripperCommand command) {
  return {command == core::GripperCommand::closed ? kFingerClosed : kFingerOpen, kFingerForce};
}

}  // namespace

void build_port_commands(const core::Commands& commands, const ArmTargets& arms,
                         const core::JointStates& measured, PortCommands& out) {
  out.joints.position = measured.position;
  if (!commands.targets_valid) {
    out.twist = {};
    const auto& left = measured.position;
    out.grippers.left = {left[core::port_joint::gripper_left_first], kFingerForce};
    out.grippers.right = {left[core::port_joint::gripper_right_first], kFingerForce};
    return;
  }
  out.joints.position[core::port_joint::torso] = commands.torso.position;
  out.joints.position[core::port_joint::head_pan] = commands.head.pan;
  out.joints.position[core::port_joint::head_tilt] = commands.head.tilt;
  for (const core::Side side : core::kSides) {
    const std::size_t first = arm_first_joint(side);
    const core::ArmJoints& q = arms.q[core::index(side)];
    for (std::size_t i = 0; i < core::kArmJointCount; ++i) out.joints.position[first + i] = q[i];
  }
  out.twist = {commands.base.vx, commands.base.vy, commands.base.wz};
  out.grippers.left = gripper(commands.arms[core::index(core::Side::left)].gripper);
  out.grippers.right = gripper(commands.arms[core::index(core::Side::right)].gripper);
}

}  // namespace bodyfollow::session
