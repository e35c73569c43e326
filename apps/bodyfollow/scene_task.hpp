#pragma once
// A study scene's task as the demo's scripted operator sees it: the first object, where it
// must end up (the bottom of its target region), and its body in the MuJoCo model.
#include <string>

#include "bodyfollow/core/controller_config.hpp"
#include "bodyfollow/core/geometry.hpp"
#include "bodyfollow/session/scripted_operator.hpp"
#include "bodyfollow/sim/mujoco_robot.hpp"
#include "bodyfollow/sim/scene_description.hpp"

namespace bodyfollow::app {

struct SceneTask {
  std::string object;
  core::Vec3 p_W_start;  // bottom centre at the start
  core::Vec3 p_W_place;  // centre of the target region's floor
  sim::TargetRegion target;
  double height = 0.0;  // m
  // Furniture right above the object (a shelf board): it must be pulled out before lifting.
  bool covered = false;
  int body = -1;  // MuJoCo body of the object
};

// Throws std::runtime_error naming the scene when it has no movable object or its target or
// body is missing.
[[nodiscard]] SceneTask first_task(const sim::SceneDescription& scene, const mjModel& model);

// The object's bottom centre now.
[[nodiscard]] core::Vec3 object_position(const SceneTask& task, const mjData& data);

// The object's centre (bottom centre + half its height) inside its target region: where it
// counts as placed (scene_description.hpp).
[[nodiscard]] bool in_target(const SceneTask& task, const core::Vec3& p_W_bottom);

// The scripted operator for this task: the hand on the object's side, the workspace region
// of the controller, out of a shelf before lifting, straight up from an open table.
[[nodiscard]] session::ScriptedOperatorConfig scripted_operator_config(
    const SceneTask& task, const sim::SceneDescription& scene,
    const core::ControllerConfig& controller);

}  // namespace bodyfollow::app
