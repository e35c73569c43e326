#pragma once
// The MJCF of a scene, generated from its description: the robot (included from
// models/tiago_dual_omni/tiago_dual_omni.xml), a floor, lights, the furniture boxes and the
// objects on free joints. models/scenes/<name>.xml is this output (a test keeps it so).
#include <string>

#include "bodyfollow/sim/scene_description.hpp"

namespace bodyfollow::sim {

// The contype of a cloth particle, and of nothing else: the particles touch everything but
// each other (contype 4 matches no conaffinity, conaffinity 3 matches all), and the simulator
// finds them by it (pinch_noslip.hpp).
inline constexpr int kClothParticleContype = 4;

[[nodiscard]] std::string generate_scene_mjcf(const SceneDescription& scene);

}  // namespace bodyfollow::sim
