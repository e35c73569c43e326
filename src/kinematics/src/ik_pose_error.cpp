#include "bodyfollow/kinematics/ik_pose_error.hpp"

#include <cmath>

namespace bodyfollow::kinematics {

PoseError pose_error(const Pose& X_RG, const Pose& X_RT) {
  PoseError e;
  e.position = X_RG.translation() - X_RT.translation();
  // Rotation vector of R_RG·R_RTᵀ through the unit quaternion, which stays well conditioned
  // at every angle (the trace formula loses its axis near π, the skew part near 0 and π).
  const Eigen::Matrix3d R_err = X_RG.linear() * X_RT.linear().transpose();
  Eigen::Quaterniond q(R_err);
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // the short way round: angle in [0, π]
  const double s = q.vec().norm();
  if (s < 1e-9) {
    e.orientation = (2.0 / q.w()) * q.vec();  // angle/s → 2/w as the angle goes to 0
  } else {
    e.orientation = (2.0 * std::atan2(s, q.w()) / s) * q.vec();
  }
  return e;
}

}  // namespace bodyfollow::kinematics
