#include "replay_video.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bodyfollow/eval/replay.hpp"
#include "bodyfollow/gui/display_renderer.hpp"
#include "bodyfollow/gui/mp4_writer.hpp"
#include "bodyfollow/gui/session_snapshot.hpp"
#include "bodyfollow/session/port_commands.hpp"
#include "bodyfollow/sim/mujoco_robot.hpp"
#include "bodyfollow/sim/scene_description.hpp"
#include "data_paths.hpp"

namespace bodyfollow::app {
namespace {

bool is_scene(const std::string& name) {
  return std::any_of(sim::kSceneNames.begin(), sim::kSceneNames.end(),
                     [&](const char* s) { return name == s; });
}

// The gripper targets the session sent with this tick's commands (port_commands.cpp).
core::GripperTargets grippers(const eval::TickRecord& r) {
  core::GripperTargets g;
  core::GripperTarget* out[2] = {&g.left, &g.right};
  for (std::size_t s = 0; s < core::kSideCount; ++s) {
    const bool closed = r.result.commands.arms[s].gripper == core::GripperCommand::closed;
    out[s]->finger_position = !r.result.commands.targets_valid ? r.robot.arms[s].fingers[0]
                              : closed                         ? session::kFingerClosed
                                                               : session::kFingerOpen;
    out[s]->max_force = session::kFingerForce;
  }
  return g;
}

}  // namespace

ReplayVideoResult render_replay_video(const eval::Session& session,
                                      const std::filesystem::path& mp4, double fps) {
  const eval::SessionMeta& meta = session.meta;
  if (!is_scene(meta.task)) {
    throw std::runtime_error("replay --video: the log's task '" + meta.task +
                             "' is not a simulator scene; only simulated sessions re-render");
  }
  if (session.ticks.empty()) throw std::runtime_error("replay --video: the log has no ticks");
  const auto scene = sim::load_scene_description(sim::scene_yaml_path(data_dir(), meta.task));
  sim::SimConfig sim_config;
  sim_config.seed = meta.seed;
  sim_config.initial_base = scene.robot_start;
  sim::MujocoRobot robot(sim::scene_mjcf_path(data_dir(), meta.task), sim_config);
  const auto model = kinematics::RobotModel::from_urdf_file(default_urdf());
  const core::ControllerConfig controller = eval::controller_config_from(meta, "log header");

  gui::DisplayRenderer renderer;
  gui::SessionSnapshotBuilder builder(model);
  gui::DisplaySnapshot snapshot;
  gui::Mp4Options options;
  options.frames_per_second = fps;
  gui::Mp4Writer video(mp4, options);
  gui::PortSensors sensors;
  core::JointStates joints;
  core::BaseOdometryState odometry;
  ReplayVideoResult result;
  const double start = session.ticks.front().t;
  double next_frame = start;
  for (std::size_t k = 0; k < session.ticks.size(); ++k) {
    const eval::TickRecord& r = session.ticks[k];
    robot.read_joint_states(joints);
    robot.read_odometry(odometry);
    const auto& q = joints.position;
    result.max_joint_difference =
        std::max({result.max_joint_difference, std::abs(q[core::port_joint::torso] - r.robot.torso),
                  std::abs(q[core::port_joint::head_pan] - r.robot.head_pan)});
    for (std::size_t s = 0; s < core::kSideCount; ++s) {
      const std::size_t first =
          s == 0 ? core::port_joint::arm_left_first : core::port_joint::arm_right_first;
      for (std::size_t i = 0; i < core::kArmJointCount; ++i) {
        result.max_joint_difference =
            std::max(result.max_joint_difference, std::abs(q[first + i] - r.robot.arms[s].q[i]));
      }
    }
    result.max_base_difference =
        std::max(result.max_base_difference,
                 std::hypot(odometry.x - r.robot.odometry.x, odometry.y - r.robot.odometry.y));
    if (r.t >= next_frame) {
      sensors.read_into(robot, builder, snapshot);
      builder.fill(r.robot, r.result, r.perception, controller, snapshot);
      snapshot.task_elapsed_s = r.t - start;
      if (!video.write(renderer.render(snapshot))) {
        throw std::runtime_error("replay --video: " + video.error());
      }
      ++result.frames;
      next_frame += 1.0 / fps;
    }
    core::JointTargets targets;
    targets.position = r.joint_targets;
    robot.send_joint_targets(targets);
    robot.send_base_twist({r.base_twist.vx, r.base_twist.vy, r.base_twist.wz});
    robot.send_gripper_targets(grippers(r));
    const double dt = k + 1 < session.ticks.size() ? session.ticks[k + 1].t - r.t : 1.0 / 100.0;
    robot.advance(dt);
  }
  video.close();
  return result;
}

}  // namespace bodyfollow::app
