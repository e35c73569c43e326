#pragma once
// Transport-neutral geometry values: plain aggregates of doubles (trivially copyable, standard
// layout, no alignment requirement) so OperatorInput, RobotState and Commands can cross a
// network or a ROS bridge unchanged. eigen_conversions.hpp turns them into Eigen types.
#include <array>
#include <cstddef>
#include <cstdint>

namespace bodyfollow::core {

struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  friend bool operator==(const Vec3&, const Vec3&) = default;
};

// Unit quaternion w + xi + yj + zk (Hamilton convention, as Eigen and ROS use).
struct Quat {
  double w = 1.0;
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  friend bool operator==(const Quat&, const Quat&) = default;
};

// Pose of a frame in another, named as the field says: X_BE is the pose of E in B, i.e.
// p = p_BE (position of E's origin in B) and q = R_BE (orientation of E in B).
struct Pose {
  Vec3 p;
  Quat q;
  friend bool operator==(const Pose&, const Pose&) = default;
};

enum class Side : std::uint8_t { left = 0, right = 1 };
inline constexpr std::size_t kSideCount = 2;
inline constexpr std::array<Side, kSideCount> kSides{Side::left, Side::right};
[[nodiscard]] constexpr std::size_t index(Side side) {
  return static_cast<std::size_t>(side);
}

}  // namespace bodyfollow::core
