#pragma once
// Minimum-jerk point-to-point movement (Flash and Hogan 1985, J. Neurosci. 5(7):1688-1703):
// the path that minimises the integrated squared jerk between two rest states is a straight
// line travelled with s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5, tau = t / T. Velocity and
// acceleration are zero at both ends; speed is a bell peaking at 1.875 D / T at T / 2.
// Orientation: the same time law along the shortest great arc (slerp). Allocation-free.
#include "bodyfollow/core/geometry.hpp"

namespace bodyfollow::eval {

// The normalised time law and its derivatives with respect to tau; tau is clamped to [0, 1].
[[nodiscard]] double min_jerk_s(double tau);
[[nodiscard]] double min_jerk_ds(double tau);
[[nodiscard]] double min_jerk_dds(double tau);
// The inverse of min_jerk_s: the normalised time at which a share s of the way is covered
// (s clamped to [0, 1]); to about 1e-9 in time inside, in share near the ends, where the law
// is flat.
[[nodiscard]] double min_jerk_tau(double s);

// A straight-line min-jerk movement of a point, from start (at start_time) to end (at
// start_time + duration); before it the point is at start, after it at end.
struct MinJerkVec3 {
  core::Vec3 start;
  core::Vec3 end;
  double start_time = 0.0;  // s
  double duration = 0.0;    // s; zero means a jump at start_time

  [[nodiscard]] double end_time() const { return start_time + duration; }
  [[nodiscard]] core::Vec3 position(double t) const;
  [[nodiscard]] core::Vec3 velocity(double t) const;      // m/s
  [[nodiscard]] core::Vec3 acceleration(double t) const;  // m/s^2
};

// An orientation rotated from start to end along the shortest arc with the min-jerk time law.
struct MinJerkQuat {
  core::Quat start;
  core::Quat end;
  double start_time = 0.0;  // s
  double duration = 0.0;    // s

  [[nodiscard]] double end_time() const { return start_time + duration; }
  [[nodiscard]] core::Quat orientation(double t) const;
  // rad/s: the magnitude of the angular velocity at t.
  [[nodiscard]] double angular_speed(double t) const;
};

// Small vector helpers used by the human model.
[[nodiscard]] inline core::Vec3 add(const core::Vec3& a, const core::Vec3& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
[[nodiscard]] inline core::Vec3 sub(const core::Vec3& a, const core::Vec3& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
[[nodiscard]] inline core::Vec3 scale(const core::Vec3& a, double k) {
  return {a.x * k, a.y * k, a.z * k};
}
[[nodiscard]] inline double dot(const core::Vec3& a, const core::Vec3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
[[nodiscard]] double norm(const core::Vec3& a);
// rad: the angle of the rotation between two unit quaternions.
[[nodiscard]] double angle_between(const core::Quat& a, const core::Quat& b);

}  // namespace bodyfollow::eval
