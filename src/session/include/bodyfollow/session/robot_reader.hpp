#pragma once
// Turns what a RobotPort measures into the controller's RobotState: joint values by name
// order, base odometry, and each arm's end-effector (grasp frame) pose in base_footprint by
// forward kinematics, which the core cannot compute itself. Allocation-free after
// construction.
#include <array>

#include "bodyfollow/core/robot_port.hpp"
#include "bodyfollow/core/robot_state.hpp"
#include "bodyfollow/kinematics/chain.hpp"
#include "bodyfollow/kinematics/robot_model.hpp"

namespace bodyfollow::session {

// The port index of arm joint 0 of a side, and of its first finger.
[[nodiscard]] constexpr std::size_t arm_first_joint(core::Side side) {
  return side == core::Side::left ? core::port_joint::arm_left_first
                                  : core::port_joint::arm_right_first;
}
[[nodiscard]] constexpr std::size_t gripper_first_joint(core::Side side) {
  return side == core::Side::left ? core::port_joint::gripper_left_first
                                  : core::port_joint::gripper_right_first;
}

class RobotReader {
 public:
  // Uses the named chains left_body / right_body (base_footprint -> grasping frame).
  explicit RobotReader(const kinematics::RobotModel& model);

  void read(const core::JointStates& joints, const core::BaseOdometryState& odometry,
            core::RobotState& out) const;

  // The grasp frame of one arm in base_footprint for a torso height and arm joints.
  [[nodiscard]] kinematics::Pose end_effector(core::Side side, double torso,
                                              const core::ArmJoints& q) const;

 private:
  std::array<kinematics::Chain, core::kSideCount> body_chains_;
};

}  // namespace bodyfollow::session
