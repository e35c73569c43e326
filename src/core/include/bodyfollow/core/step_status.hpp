#pragma once
// Outcome of one controller step. Anything but ok means the inputs were rejected and the
// commands are a safe hold: zero velocities, every position target unchanged.
#include <cstdint>

namespace bodyfollow::core {

enum class StepStatus : std::uint8_t {
  ok = 0,
  rejected_non_finite,           // NaN or infinity in an input
  rejected_non_unit_quaternion,  // |norm - 1| above input.quaternion_tolerance
  rejected_out_of_range,         // finite but beyond input.max_magnitude (would overflow)
  rejected_time_went_back,       // t earlier than the previous accepted tick
};

// Which input the rejection is about (the first one found, in this order).
enum class InputField : std::uint8_t {
  none = 0,
  time,
  headset_orientation,
  hand_pose_left,
  hand_pose_right,
  touchpad_left,
  touchpad_right,
  torso,
  head_joints,
  arm_joints_left,
  arm_joints_right,
  fingers_left,
  fingers_right,
  end_effector_left,
  end_effector_right,
  odometry,
};

struct InputFault {
  InputField field = InputField::none;
  double value = 0.0;  // the offending number (the norm for a non-unit quaternion)
  friend bool operator==(const InputFault&, const InputFault&) = default;
};

}  // namespace bodyfollow::core
