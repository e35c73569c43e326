// `bodyfollow sim`: run the simulated robot in a study scene headless: under the controller
// (`--mode baseline|coupled`, with the scripted, an idle or a desktop operator), or holding the
// home pose or a scripted motion without it; write head-camera snapshots; regenerate the MJCF.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "bodyfollow/eval/task_plan.hpp"
#include "bodyfollow/session/scripted_operator.hpp"
#include "bodyfollow/session/session.hpp"
#include "bodyfollow/sim/mujoco_robot.hpp"
#include "bodyfollow/sim/png_writer.hpp"
#include "bodyfollow/sim/realtime_pacer.hpp"
#include "bodyfollow/sim/robot_mjcf.hpp"
#include "bodyfollow/sim/safety_world_builder.hpp"
#include "bodyfollow/sim/scene_description.hpp"
#include "bodyfollow/sim/scene_mjcf.hpp"
#include "bodyfollow/sim/task_monitor.hpp"
#include "commands.hpp"
#include "data_paths.hpp"
#include "desktop_operator.hpp"

namespace bodyfollow::app {
namespace {

struct SimOptions {
  std::string scene = "training";
  std::string motion = "hold";
  std::string mode;  // baseline | coupled: the controller drives the robot
  std::string operator_kind = "scripted";
  bool realtime = false;
  bool unguarded = false;
  double seconds = 5.0;
  double control_period = 0.01;
  double physics_timestep = 0.002;
  std::uint64_t seed = 1;
  std::string snapshot;
  double head_pan = 0.0;
  double head_tilt = 0.0;
  std::string write_robot_mjcf;
  bool write_scenes = false;
};

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
  std::printf("wrote %s\n", path.string().c_str());
}

// A scripted motion for trying the simulator before the controller drives it: the base
// drives a slow square-ish loop, the torso rises, the head pans.
void scripted_motion(sim::MujocoRobot& robot, double t) {
  core::BaseTwistCommand twist;
  twist.vx = 0.1 * std::sin(0.5 * t);
  twist.vy = 0.1 * std::cos(0.5 * t);
  robot.send_base_twist(twist);
  core::JointTargets targets;
  core::JointStates now;
  robot.read_joint_states(now);
  targets.position = now.position;
  targets.position[core::port_joint::torso] = 0.15 + 0.1 * std::sin(0.3 * t);
  targets.position[core::port_joint::head_pan] = 0.5 * std::sin(0.4 * t);
  robot.send_joint_targets(targets);
}

void write_snapshot(const SimOptions& o, sim::MujocoRobot& robot) {
  if (o.snapshot.empty()) return;
  core::RgbImage image;
  if (robot.read_head_camera(image) != core::PortStatus::ok) {
    throw std::runtime_error("head camera unavailable: " + robot.camera_error());
  }
  sim::write_png(o.snapshot, image);
  std::printf("wrote %s (%dx%d, %s)\n", o.snapshot.c_str(), image.width, image.height,
              robot.camera_backend().c_str());
}

// The controller against the simulator (Session): the operator is the scripted one of the
// demo (moving the scene's first object) or idle (tracked, hands still, nothing pressed).
void run_controlled(const SimOptions& o, const sim::SceneDescription& scene) {
  config::AppConfig config;
  config.robot.control_rate = static_cast<int>(std::lround(1.0 / o.control_period));
  config.controller.modes = core::all_channels(o.mode == "coupled" ? core::ChannelMode::coupled
                                                                   : core::ChannelMode::baseline);
  sim::SimConfig sim_config;
  sim_config.physics_timestep = o.physics_timestep;
  sim_config.seed = o.seed;
  sim_config.initial_base = scene.robot_start;
  sim::MujocoRobot robot(sim::scene_mjcf_path(data_dir(), o.scene), sim_config);
  const auto model = kinematics::RobotModel::from_urdf_file(default_urdf());
  session::Session loop(config, model, robot);
  // Guarded like the demo and the study (docs/safety.md, "In the session loop"): the world the
  // safety layer sees is rebuilt from the simulator every tick.
  sim::SafetyWorldBuilder world(scene, model, robot);
  const eval::ObjectTask task = eval::scene_tasks(scene, robot.model()).front();
  session::ScriptedOperator scripted(
      eval::scripted_operator_config(task, scene.robot_start, config.controller), task.p_W_start,
      task.p_W_place);
  sim::TaskMonitor monitor(robot.model(), scene);
  core::OperatorInput idle;
  idle.headset.tracked = true;
  for (core::HandController& hand : idle.hands) {
    hand.tracked = true;
    hand.X_O_C = {{0.3, 0.0, 1.0}, {}};
  }
  std::unique_ptr<DesktopOperator> desktop;
  if (o.operator_kind == "desktop") desktop = std::make_unique<DesktopOperator>(model, 30.0);
  core::OperatorInput person;
  const bool realtime = o.realtime || desktop;  // a person needs the wall-clock pace
  sim::RealtimePacer pacer;
  double worst_lag = 0.0;
  const double start = loop.time();
  while (loop.time() - start < o.seconds) {
    if (desktop && !desktop->read(o.control_period, person)) break;
    session::OperatorView view;
    view.t = loop.time();
    view.robot = loop.observe();
    view.p_W_object = eval::object_position(task, robot.data());
    const bool use_script = o.operator_kind == "scripted" && !scripted.finished();
    const core::OperatorInput& input = desktop ? person : use_script ? scripted.act(view) : idle;
    const double now = loop.time();
    const session::SessionTick& tick =
        o.unguarded ? loop.tick(input, core::Perception{})
                    : loop.tick(input, world.update(), core::InputTiming{true, now, now});
    if (desktop) desktop->show(tick, robot, config.controller, loop.time() - start);
    monitor.update(robot.data(), robot.time());
    for (const sim::TaskEvent& e : monitor.events()) {
      std::printf(
          "  %6.2f s  %s%s%s\n", e.time - start,
          sim::kTaskEventNames[static_cast<std::size_t>(e.kind)], e.object >= 0 ? " " : "",
          e.object >= 0 ? scene.objects[static_cast<std::size_t>(e.object)].name.c_str() : "");
    }
    if (realtime) worst_lag = std::max(worst_lag, pacer.wait_until(robot.time()));
    if (monitor.task_complete() && scripted.finished()) break;
  }
  const core::RobotState& robot_state = loop.observe();
  std::printf(
      "scene %s, %s control, %s operator, %s: %.2f s simulated, base at (%.3f, %.3f, %.3f rad), "
      "task %s%s\n",
      o.scene.c_str(), o.mode.c_str(), o.operator_kind.c_str(),
      o.unguarded ? "unguarded" : "guarded", loop.time() - start, robot_state.odometry.x,
      robot_state.odometry.y, robot_state.odometry.yaw,
      monitor.task_complete() ? "complete" : "not complete",
      realtime ? (", worst lag " + std::to_string(worst_lag) + " s").c_str() : "");
  if (desktop) desktop->print_summary(robot_state);
  write_snapshot(o, robot);
}

void run_sim(const SimOptions& o) {
  const std::filesystem::path root = data_dir();
  if (!o.write_robot_mjcf.empty()) {
    write_text(o.write_robot_mjcf, sim::generate_robot_mjcf(sim::robot_urdf_path(root)));
  }
  if (o.write_scenes) {
    for (const char* name : sim::kSceneNames) {
      const auto scene = sim::load_scene_description(sim::scene_yaml_path(root, name));
      write_text(sim::scene_mjcf_path(root, name), sim::generate_scene_mjcf(scene));
    }
  }
  if (!o.write_robot_mjcf.empty() || o.write_scenes) return;

  const auto scene = sim::load_scene_description(sim::scene_yaml_path(root, o.scene));
  if (!o.mode.empty()) {
    run_controlled(o, scene);
    return;
  }
  sim::SimConfig config;
  config.physics_timestep = o.physics_timestep;
  config.seed = o.seed;
  config.initial_base = scene.robot_start;
  sim::MujocoRobot robot(sim::scene_mjcf_path(root, o.scene), config);

  sim::RealtimePacer pacer;
  double worst_lag = 0.0;
  const long ticks = std::lround(o.seconds / o.control_period);
  core::JointStates hold;
  robot.read_joint_states(hold);
  hold.position[core::port_joint::head_pan] = o.head_pan;
  hold.position[core::port_joint::head_tilt] = o.head_tilt;
  for (long k = 0; k < ticks; ++k) {
    if (o.motion == "scripted") {
      scripted_motion(robot, robot.time());
    } else {
      core::JointTargets targets;
      targets.position = hold.position;
      robot.send_joint_targets(targets);
      robot.send_base_twist({});
    }
    robot.advance(o.control_period);
    if (o.realtime) worst_lag = std::max(worst_lag, pacer.wait_until(robot.time()));
  }
  core::BaseOdometryState odom;
  robot.read_odometry(odom);
  std::printf("scene %s: %.3f s simulated, base at (%.3f, %.3f, %.3f rad)%s\n", o.scene.c_str(),
              robot.time(), odom.x, odom.y, odom.yaw,
              o.realtime ? (", worst lag " + std::to_string(worst_lag) + " s").c_str() : "");
  write_snapshot(o, robot);
}

}  // namespace

void add_sim_command(CLI::App& app) {
  auto options = std::make_shared<SimOptions>();
  auto* cmd = app.add_subcommand("sim", "Run the MuJoCo robot in a study scene, headless");
  cmd->add_option("--scene", options->scene, "training|collecting|organizing|transferring|cleaning")
      ->capture_default_str();
  cmd->add_option("--mode", options->mode,
                  "Run the controller on every channel in this mode (Table I): baseline "
                  "(touchpads) or coupled (the body follows gaze and hands)")
      ->check(CLI::IsMember({"baseline", "coupled"}));
  cmd->add_option("--operator", options->operator_kind,
                  "With --mode: scripted (the demo's operator moves the scene's first object; "
                  "it drives the body by coupled control only), idle (tracked, still) or "
                  "desktop (a person at a window: keys and mouse; paced to the wall clock and "
                  "runs until Escape unless --seconds is given)")
      ->check(CLI::IsMember({"scripted", "idle", "desktop"}))
      ->capture_default_str();
  cmd->add_option("--motion", options->motion,
                  "Without --mode: hold (home pose) or scripted (a base/torso/head motion, no "
                  "controller)")
      ->check(CLI::IsMember({"hold", "scripted"}))
      ->capture_default_str();
  cmd->add_flag("--realtime", options->realtime,
                "Pace to the wall clock (else as fast as possible)");
  cmd->add_flag("--unguarded", options->unguarded,
                "With --mode: run the controller without the safety layer (docs/safety.md), as "
                "the scenario tests' control cases do; for comparisons only, never on a robot");
  cmd->add_option("--seconds", options->seconds, "Simulated time, s")->capture_default_str();
  cmd->add_option("--control-period", options->control_period, "Controller tick, s")
      ->capture_default_str();
  cmd->add_option("--physics-timestep", options->physics_timestep, "MuJoCo step, s")
      ->capture_default_str();
  cmd->add_option("--seed", options->seed, "Seed of the simulation")->capture_default_str();
  cmd->add_option("--snapshot", options->snapshot, "Write the head-camera view as PNG at the end");
  cmd->add_option("--head-pan", options->head_pan, "Head pan held in the hold motion, rad")
      ->capture_default_str();
  cmd->add_option("--head-tilt", options->head_tilt,
                  "Head tilt held in the hold motion, rad (negative looks down)")
      ->capture_default_str();
  cmd->add_option("--write-robot-mjcf", options->write_robot_mjcf,
                  "Regenerate the robot MJCF from the URDF into this file, then exit");
  cmd->add_flag("--write-scenes", options->write_scenes,
                "Regenerate models/scenes/*.xml from their YAML descriptions, then exit");
  cmd->callback([options, cmd] {
    if (options->operator_kind == "desktop" && options->mode.empty()) {
      throw std::runtime_error("sim: --operator desktop needs --mode baseline|coupled");
    }
    if (options->operator_kind == "desktop" && cmd->count("--seconds") == 0) {
      options->seconds = std::numeric_limits<double>::infinity();
    }
    run_sim(*options);
  });
}

}  // namespace bodyfollow::app
