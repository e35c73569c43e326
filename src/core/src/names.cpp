#include "bodyfollow/core/names.hpp"

namespace bodyfollow::core {

std::string_view to_string(Side side) noexcept {
  return side == Side::left ? "left" : "right";
}

std::string_view to_string(Rule rule) noexcept {
  switch (rule) {
    case Rule::none:
      return "none";
    case Rule::safe_hold:
      return "safe_hold";
    case Rule::tracking_lost:
      return "tracking_lost";
    case Rule::headset:
      return "headset";
    case Rule::clutch:
      return "clutch";
    case Rule::touchpad:
      return "touchpad";
    case Rule::eq2_head_tilt:
      return "eq2_head_tilt";
    case Rule::eq3_head_pan:
      return "eq3_head_pan";
    case Rule::eq4_arm_height:
      return "eq4_arm_height";
    case Rule::eq5_arm_reach:
      return "eq5_arm_reach";
    case Rule::eq6_torso_sum:
      return "eq6_torso_sum";
    case Rule::eq7_priority:
      return "eq7_priority";
    case Rule::eq7_conflict:
      return "eq7_conflict";
  }
  return "?";
}

std::string_view to_string(Boundary boundary) noexcept {
  switch (boundary) {
    case Boundary::none:
      return "none";
    case Boundary::upper:
      return "upper";
    case Boundary::lower:
      return "lower";
    case Boundary::x_max:
      return "x_max";
    case Boundary::x_min:
      return "x_min";
    case Boundary::y_max:
      return "y_max";
    case Boundary::y_min:
      return "y_min";
    case Boundary::z_max:
      return "z_max";
    case Boundary::z_min:
      return "z_min";
  }
  return "?";
}

std::string_view to_string(ArmMode mode) noexcept {
  switch (mode) {
    case ArmMode::paused:
      return "paused";
    case ArmMode::active:
      return "active";
    case ArmMode::homing:
      return "homing";
  }
  return "?";
}

std::string_view to_string(ArmTransition transition) noexcept {
  switch (transition) {
    case ArmTransition::none:
      return "none";
    case ArmTransition::activated:
      return "activated";
    case ArmTransition::paused:
      return "paused";
    case ArmTransition::homing_started:
      return "homing_started";
    case ArmTransition::homed:
      return "homed";
    case ArmTransition::homing_timed_out:
      return "homing_timed_out";
    case ArmTransition::tracking_lost:
      return "tracking_lost";
    case ArmTransition::tracking_regained:
      return "tracking_regained";
  }
  return "?";
}

std::string_view to_string(GripperCommand command) noexcept {
  return command == GripperCommand::closed ? "closed" : "open";
}

std::string_view to_string(ChannelMode mode) noexcept {
  const auto i = static_cast<std::size_t>(mode);
  return i < kChannelModeNames.size() ? kChannelModeNames[i] : "?";
}

std::string_view to_string(BaseSpeedMode mode) noexcept {
  return mode == BaseSpeedMode::slow ? "slow" : "fast";
}

std::string_view to_string(Button button) noexcept {
  switch (button) {
    case Button::grip:
      return "grip";
    case Button::menu:
      return "menu";
    case Button::trigger:
      return "trigger";
    case Button::touchpad:
      return "touchpad";
  }
  return "?";
}

std::string_view to_string(PadDirection direction) noexcept {
  switch (direction) {
    case PadDirection::none:
      return "none";
    case PadDirection::up:
      return "up";
    case PadDirection::down:
      return "down";
    case PadDirection::left:
      return "left";
    case PadDirection::right:
      return "right";
    case PadDirection::up_left:
      return "up_left";
    case PadDirection::up_right:
      return "up_right";
    case PadDirection::down_left:
      return "down_left";
    case PadDirection::down_right:
      return "down_right";
  }
  return "?";
}

std::string_view to_string(StepStatus status) noexcept {
  switch (status) {
    case StepStatus::ok:
      return "ok";
    case StepStatus::rejected_non_finite:
      return "rejected_non_finite";
    case StepStatus::rejected_non_unit_quaternion:
      return "rejected_non_unit_quaternion";
    case StepStatus::rejected_out_of_range:
      return "rejected_out_of_range";
    case StepStatus::rejected_time_went_back:
      return "rejected_time_went_back";
  }
  return "?";
}

std::string_view to_string(InputField field) noexcept {
  switch (field) {
    case InputField::none:
      return "none";
    case InputField::time:
      return "time";
    case InputField::headset_orientation:
      return "headset_orientation";
    case InputField::hand_pose_left:
      return "hand_pose_left";
    case InputField::hand_pose_right:
      return "hand_pose_right";
    case InputField::touchpad_left:
      return "touchpad_left";
    case InputField::touchpad_right:
      return "touchpad_right";
    case InputField::torso:
      return "torso";
    case InputField::head_joints:
      return "head_joints";
    case InputField::arm_joints_left:
      return "arm_joints_left";
    case InputField::arm_joints_right:
      return "arm_joints_right";
    case InputField::fingers_left:
      return "fingers_left";
    case InputField::fingers_right:
      return "fingers_right";
    case InputField::end_effector_left:
      return "end_effector_left";
    case InputField::end_effector_right:
      return "end_effector_right";
    case InputField::odometry:
      return "odometry";
  }
  return "?";
}

}  // namespace bodyfollow::core
