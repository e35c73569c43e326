#pragma once
// A Session on the simulated robot in a study scene, for the session tests.
#include <filesystem>
#include <memory>

#include "bodyfollow/session/session.hpp"
#include "bodyfollow/sim/mujoco_robot.hpp"
#include "bodyfollow/sim/scene_description.hpp"

namespace bodyfollow::session::testing {

inline std::filesystem::path source_dir() {
  return BODYFOLLOW_SOURCE_DIR;
}

struct SessionRig {
  explicit SessionRig(const std::string& scene_name = "training", std::uint64_t seed = 1)
      : scene(sim::load_scene_description(sim::scene_yaml_path(source_dir(), scene_name))),
        model(kinematics::RobotModel::from_urdf_file(
            source_dir() / "models/tiago_dual_omni/tiago_dual_omni.urdf")) {
    sim::SimConfig sim_config;
    sim_config.seed = seed;
    sim_config.initial_base = scene.robot_start;
    robot = std::make_unique<sim::MujocoRobot>(sim::scene_mjcf_path(source_dir(), scene_name),
                                               sim_config);
    config.controller.modes = core::all_channels(core::ChannelMode::coupled);
    loop = std::make_unique<Session>(config, model, *robot);
  }

  sim::SceneDescription scene;
  kinematics::RobotModel model;
  config::AppConfig config;
  std::unique_ptr<sim::MujocoRobot> robot;
  std::unique_ptr<Session> loop;
};

// Both hands tracked and at rest, the headset level (camera at its default tilt).
inline core::OperatorInput resting_operator() {
  core::OperatorInput input;
  input.headset.tracked = true;
  for (core::HandController& hand : input.hands) {
    hand.tracked = true;
    hand.X_O_C = {{0.3, 0.0, 1.0}, {}};
  }
  return input;
}

}  // namespace bodyfollow::session::testing
