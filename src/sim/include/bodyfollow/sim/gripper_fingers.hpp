#pragma once
// The four finger links of the TIAGo++ grippers, and which of a model's geoms are theirs: the
// task monitor's grasp test and the pinch's no-slip solver both look for finger contacts.
#include <array>
#include <cstdint>
#include <vector>

#include <mujoco/mujoco.h>

namespace bodyfollow::sim {

// In the order of the finger index 2 * side + finger (side 0 left, 1 right), so the two
// fingers of one gripper are f and f ^ 1.
inline constexpr std::array<const char*, 4> kFingerBodies{
    "gripper_left_left_finger_link", "gripper_left_right_finger_link",
    "gripper_right_left_finger_link", "gripper_right_right_finger_link"};

// The bit of finger index f in a set of touching fingers.
inline constexpr unsigned finger_bit(int f) {
  return 1U << f;
}

// Whether the finger set (bits finger_bit(f)) holds both fingers of gripper `side` (0 left,
// 1 right): the object or particle they touch is pinched between them.
inline constexpr bool both_fingers(unsigned fingers, int side) {
  const unsigned pair = 0x3U << (2 * side);
  return (fingers & pair) == pair;
}

// Per geom of m: the index of the finger it belongs to, -1 for any other geom. Throws
// std::invalid_argument naming `who` and the body when a finger body is missing.
[[nodiscard]] std::vector<std::int8_t> finger_of_geoms(const mjModel& m, const char* who);

}  // namespace bodyfollow::sim
