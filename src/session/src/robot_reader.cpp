#include "bodyfollow/session/robot_reader.hpp"

#include "bodyfollow/core/eigen_conversions.hpp"
#include "bodyfollow/kinematics/named_chains.hpp"

namespace bodyfollow::session {

RobotReader::RobotReader(const kinematics::RobotModel& model)
    : body_chains_{kinematics::named_chain(model, "left_body"),
                   kinematics::named_chain(model, "right_body")} {}

kinematics::Pose RobotReader::end_effector(core::Side side, double torso,
                                           const core::ArmJoints& q) const {
  kinematics::JointVector q_body(static_cast<int>(core::kArmJointCount) + 1);
  q_body[0] = torso;
  for (std::size_t i = 0; i < core::kArmJointCount; ++i) q_body[static_cast<int>(i) + 1] = q[i];
  kinematics::Pose X_B_EE;
  body_chains_[core::index(side)].forward(q_body, X_B_EE);
  return X_B_EE;
}

void RobotReader::read(const core::JointStates& joints, const core::BaseOdometryState& odometry,
                       core::RobotState& out) const {
  out.torso = joints.position[core::port_joint::torso];
  out.head_pan = joints.position[core::port_joint::head_pan];
  out.head_tilt = joints.position[core::port_joint::head_tilt];
  for (const core::Side side : core::kSides) {
    core::ArmMeasurement& arm = out.arms[core::index(side)];
    const std::size_t first = arm_first_joint(side);
    for (std::size_t i = 0; i < core::kArmJointCount; ++i) arm.q[i] = joints.position[first + i];
    const std::size_t finger = gripper_first_joint(side);
    arm.fingers = {joints.position[finger], joints.position[finger + 1]};
    arm.X_B_EE = core::to_pose(end_effector(side, out.torso, arm.q));
  }
  out.odometry = {odometry.x, odometry.y, odometry.yaw, odometry.vx, odometry.vy, odometry.wz};
}

}  // namespace bodyfollow::session
