#pragma once
// Between the transport-neutral values of geometry.hpp and Eigen (fixed size: no allocation).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "bodyfollow/core/geometry.hpp"

namespace bodyfollow::core {

[[nodiscard]] inline Eigen::Vector3d to_eigen(const Vec3& v) {
  return {v.x, v.y, v.z};
}
[[nodiscard]] inline Eigen::Quaterniond to_eigen(const Quat& q) {
  return Eigen::Quaterniond(q.w, q.x, q.y, q.z);
}
[[nodiscard]] inline Vec3 to_vec3(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}
[[nodiscard]] inline Quat to_quat(const Eigen::Quaterniond& q) {
  return {q.w(), q.x(), q.y(), q.z()};
}
[[nodiscard]] inline Eigen::Isometry3d to_isometry(const Pose& X) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = to_eigen(X.q).normalized().toRotationMatrix();
  T.translation() = to_eigen(X.p);
  return T;
}
[[nodiscard]] inline Pose to_pose(const Eigen::Isometry3d& T) {
  return {to_vec3(T.translation()), to_quat(Eigen::Quaterniond(T.rotation()))};
}

}  // namespace bodyfollow::core
