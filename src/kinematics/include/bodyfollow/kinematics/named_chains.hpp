#pragma once
// The chains the rest of the system asks for by name (CLI, IK, GUI, metrics).
#include <array>
#include <optional>
#include <string_view>

#include "bodyfollow/core/names.hpp"
#include "bodyfollow/kinematics/robot_model.hpp"

namespace bodyfollow::kinematics {

struct ChainSpec {
  std::string_view name;
  std::string_view root;
  std::string_view tip;
  std::string_view description;
};

// One chain per line: a table.
// clang-format off
inline constexpr std::array<ChainSpec, 7> kNamedChains{{
    {"left_arm", "torso_lift_link", "arm_left_tool_link", "7-DoF left arm (the IK chain of the public baseline)"},
    {"right_arm", "torso_lift_link", "arm_right_tool_link", "7-DoF right arm (the IK chain of the public baseline)"},
    {"left_grasp", "torso_lift_link", "gripper_left_grasping_frame", "7-DoF left arm to the grasping frame"},
    {"right_grasp", "torso_lift_link", "gripper_right_grasping_frame", "7-DoF right arm to the grasping frame"},
    {"left_body", "base_footprint", "gripper_left_grasping_frame", "8-DoF torso lift + left arm, in the base frame"},
    {"right_body", "base_footprint", "gripper_right_grasping_frame", "8-DoF torso lift + right arm, in the base frame"},
    {"head_camera", "base_footprint", "head_front_camera_link", "torso lift + head pan/tilt to the camera"},
}};
// clang-format on

[[nodiscard]] inline std::optional<ChainSpec> find_chain_spec(std::string_view name) {
  for (const ChainSpec& spec : kNamedChains) {
    if (spec.name == name) return spec;
  }
  return std::nullopt;
}

// The named chain; throws std::invalid_argument listing the valid names for an unknown one.
[[nodiscard]] Chain named_chain(const RobotModel& model, std::string_view name);
// One side's chain of a kind ("arm", "grasp" or "body"): named_chain(model, "<side>_<kind>").
[[nodiscard]] Chain named_chain(const RobotModel& model, core::Side side, std::string_view kind);

}  // namespace bodyfollow::kinematics
