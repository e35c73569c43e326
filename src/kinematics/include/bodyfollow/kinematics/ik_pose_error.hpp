#pragma once
// The 6-D error between a target pose and a reached pose, both in the chain's root frame R,
// as KDL::diff and TRAC-IK measure it: position difference and rotation vector.
#include <Eigen/Core>
#include <algorithm>

#include "bodyfollow/kinematics/types.hpp"

namespace bodyfollow::kinematics {

struct PoseError {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();     // p_RG − p_RT, m
  Eigen::Vector3d orientation = Eigen::Vector3d::Zero();  // log(R_RG · R_RTᵀ) in R, rad

  [[nodiscard]] double position_norm() const { return position.norm(); }
  [[nodiscard]] double orientation_norm() const { return orientation.norm(); }
  // Largest component of the six: the criterion of TRAC-IK and KDL's Equal(Twist, eps).
  [[nodiscard]] double max_component() const {
    return std::max(position.cwiseAbs().maxCoeff(), orientation.cwiseAbs().maxCoeff());
  }
  // ‖Δp‖² + w²‖θ‖², with w the orientation weight in m/rad: the quantity IK minimises.
  [[nodiscard]] double weighted_squared(double orientation_weight) const {
    return position.squaredNorm() +
           orientation_weight * orientation_weight * orientation.squaredNorm();
  }
};

// Error of reaching X_RT when X_RG (the goal) was asked for.
[[nodiscard]] PoseError pose_error(const Pose& X_RG, const Pose& X_RT);

}  // namespace bodyfollow::kinematics
