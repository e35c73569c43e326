#include "bodyfollow/session/arm_ik.hpp"

#include "bodyfollow/core/eigen_conversions.hpp"
#include "bodyfollow/kinematics/named_chains.hpp"

namespace bodyfollow::session {

ArmIk::ArmIk(const kinematics::RobotModel& model, core::Side side,
             const kinematics::IkConfig& config)
    : torso_chain_(model.chain("base_footprint", "torso_lift_link")),
      solver_(kinematics::named_chain(model, side, "grasp"), config) {}

kinematics::IkResult ArmIk::track(const core::Pose& X_B_EE_target, double torso,
                                  const core::ArmJoints& q, double dt) {
  kinematics::JointVector q_torso(1);
  q_torso[0] = torso;
  kinematics::Pose X_BT;
  torso_chain_.forward(q_torso, X_BT);
  const kinematics::Pose X_T_EE = X_BT.inverse(Eigen::Isometry) * core::to_isometry(X_B_EE_target);
  kinematics::JointVector q_arm(static_cast<int>(core::kArmJointCount));
  for (std::size_t i = 0; i < core::kArmJointCount; ++i) q_arm[static_cast<int>(i)] = q[i];
  return solver_.track(X_T_EE, q_arm, dt);
}

double ArmIk::condition(const core::ArmJoints& q) const {
  kinematics::JointVector q_arm(static_cast<int>(core::kArmJointCount));
  for (std::size_t i = 0; i < core::kArmJointCount; ++i) q_arm[static_cast<int>(i)] = q[i];
  kinematics::Pose X_T_EE;
  kinematics::Jacobian J;
  solver_.chain().forward_and_jacobian(q_arm, X_T_EE, J);
  return kinematics::manipulability(J).condition;
}

}  // namespace bodyfollow::session
