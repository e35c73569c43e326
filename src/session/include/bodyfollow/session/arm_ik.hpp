#pragma once
// One arm's inverse kinematics for the control loop: the controller's end-effector target in
// base_footprint, re-expressed in torso_lift_link (the 7-DoF IK chain's root) at the measured
// torso height, tracked by IkSolver::track from the measured joints. The torso moves by its
// own rules (eqs. 2, 4, 6), so the arm chain excludes it.
#include "bodyfollow/core/geometry.hpp"
#include "bodyfollow/core/robot_state.hpp"
#include "bodyfollow/kinematics/ik_solver.hpp"
#include "bodyfollow/kinematics/robot_model.hpp"

namespace bodyfollow::session {

class ArmIk {
 public:
  // Chains: <side>_grasp (torso_lift_link -> grasping frame) and base_footprint ->
  // torso_lift_link. Throws std::invalid_argument for an invalid IK configuration.
  ArmIk(const kinematics::RobotModel& model, core::Side side, const kinematics::IkConfig& config);

  // One tracking step of dt toward X_B_EE_target from the measured arm joints q.
  [[nodiscard]] kinematics::IkResult track(const core::Pose& X_B_EE_target, double torso,
                                           const core::ArmJoints& q, double dt);

  // Condition number of the arm Jacobian (the IK chain, torso excluded) at arm joints q:
  // the safety layer's singularity measure. +inf at a singularity.
  [[nodiscard]] double condition(const core::ArmJoints& q) const;

 private:
  kinematics::Chain torso_chain_;  // base_footprint -> torso_lift_link (torso_lift_joint)
  kinematics::IkSolver solver_;
};

}  // namespace bodyfollow::session
