#pragma once
// Distances the safety rules measure: a point to a furniture box, a laser point to the base
// footprint, and planar frame changes between W and B.
#include <cmath>
#include <limits>

#include "bodyfollow/core/safety_report.hpp"
#include "bodyfollow/core/safety_world.hpp"

namespace bodyfollow::core {

// The nearest point of a solid box to p: distance, the unit direction from p toward it, and
// where p is relative to the box. Inside, the distance is 0 and the direction points deeper
// (away from the nearest face).
struct BoxContact {
  double distance = std::numeric_limits<double>::infinity();
  Vec3 toward;
  EndEffectorContact kind = EndEffectorContact::none;
};
[[nodiscard]] BoxContact box_contact(const SafetyBox& box, const Vec3& p_W) noexcept;

// An open-topped box ignores points over its interior (they may go down into it).
[[nodiscard]] bool over_open_interior(const SafetyBox& box, const Vec3& p_W) noexcept;

// A laser point outside the footprint rectangle: its clearance, the unit direction from the
// nearest footprint point q toward it, and q.
struct FootprintContact {
  bool outside = false;
  double clearance = 0.0;
  PlanarPoint toward;
  PlanarPoint q;
};
[[nodiscard]] FootprintContact footprint_contact(double half_length, double half_width,
                                                 const PlanarPoint& p_B) noexcept;

[[nodiscard]] inline Vec3 to_world(const PlanarPose& X_W_B, const Vec3& p_B) noexcept {
  const double c = std::cos(X_W_B.yaw);
  const double s = std::sin(X_W_B.yaw);
  return {X_W_B.x + c * p_B.x - s * p_B.y, X_W_B.y + s * p_B.x + c * p_B.y, p_B.z};
}
[[nodiscard]] inline Vec3 rotate_to_world(double yaw, const Vec3& v_B) noexcept {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  return {c * v_B.x - s * v_B.y, s * v_B.x + c * v_B.y, v_B.z};
}
[[nodiscard]] inline Vec3 rotate_to_base(double yaw, const Vec3& v_W) noexcept {
  return rotate_to_world(-yaw, v_W);
}

[[nodiscard]] inline double dot(const Vec3& a, const Vec3& b) noexcept {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
[[nodiscard]] inline bool finite(const Vec3& v) noexcept {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
[[nodiscard]] bool valid_box(const SafetyBox& box) noexcept;

}  // namespace bodyfollow::core
