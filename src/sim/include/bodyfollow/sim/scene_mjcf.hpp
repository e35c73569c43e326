#pragma once
// The MJCF of a scene, generated from its description: the robot (included from
// models/tiago_dual_omni/tiago_dual_omni.xml), a floor, lights, the furniture boxes and the
// objects on free joints. models/scenes/<name>.xml is this output (a test keeps it so).
#include <string>

#include "bodyfollow/sim/scene_description.hpp"

namespace bodyfollow::sim {

[[nodiscard]] std::string generate_scene_mjcf(const SceneDescription& scene);

}  // namespace bodyfollow::sim
