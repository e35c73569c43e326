#include "bodyfollow/eval/sim_recording.hpp"

#include <Eigen/Geometry>
#include <algorithm>

#include "bodyfollow/config/yaml_writer.hpp"
#include "bodyfollow/core/eigen_conversions.hpp"

namespace bodyfollow::eval {
namespace {

TaskEventKind record_kind(sim::TaskEventKind kind) {
  switch (kind) {
    case sim::TaskEventKind::grasped:
      return TaskEventKind::grasp;
    case sim::TaskEventKind::released:
      return TaskEventKind::release;
    case sim::TaskEventKind::placed:
      return TaskEventKind::place;
    case sim::TaskEventKind::task_complete:
      return TaskEventKind::task_complete;
    case sim::TaskEventKind::knocked_over:
      break;  // not a logged event (the log format predates it); trials.csv names it
  }
  return TaskEventKind::none;
}

}  // namespace

SessionMeta sim_session_meta(const sim::SceneDescription& scene, const config::AppConfig& config,
                             const std::string& participant, const std::string& interface,
                             std::uint64_t seed) {
  SessionMeta meta;
  meta.participant = participant;
  meta.task = scene.name;
  meta.interface = interface;
  meta.modes = config.controller.modes;
  meta.seed = seed;
  meta.config_yaml = config::to_yaml(config);
  meta.config_hash = config_hash(meta.config_yaml);
  meta.software_version = std::string(software_version());
  meta.urdf = config.robot.urdf;
  for (const sim::SceneObject& object : scene.objects) {
    SceneObject o;
    o.name = object.name;
    for (const sim::TargetRegion& region : scene.targets) {
      if (region.name != object.target) continue;
      o.target_centre = {region.center[0], region.center[1], region.center[2]};
      o.target_size = {region.size[0], region.size[1], region.size[2]};
    }
    meta.objects.push_back(o);
  }
  return meta;
}

void fill_tick_record(const session::SessionTick& tick, const sim::TaskMonitor& monitor,
                      TickRecord& out) noexcept {
  out.t = tick.t;
  out.input = tick.input;
  out.robot = tick.robot;
  out.perception = tick.perception;
  out.result = tick.step;
  for (std::size_t s = 0; s < core::kSideCount; ++s) {
    out.ik[s] = {tick.ik[s].solved_this_tick, static_cast<std::uint8_t>(tick.ik[s].status),
                 tick.ik[s].iterations};
  }
  out.joint_targets = tick.sent.joints.position;
  out.base_twist = {tick.sent.twist.vx, tick.sent.twist.vy, tick.sent.twist.wz};
  out.safety = summarize(tick.safety, tick.safety_applied);

  SceneTelemetry& scene = out.scene;
  const core::BaseOdometry& base = tick.robot.odometry;
  const Eigen::Isometry3d X_W_B = Eigen::Translation3d(base.x, base.y, 0.0) *
                                  Eigen::AngleAxisd(base.yaw, Eigen::Vector3d::UnitZ());
  scene.X_W_B = core::to_pose(X_W_B);
  for (std::size_t s = 0; s < core::kSideCount; ++s) {
    scene.p_W_EE[s] = core::to_vec3(X_W_B * core::to_eigen(tick.robot.arms[s].X_B_EE.p));
  }
  const auto positions = monitor.object_positions();
  scene.object_count = static_cast<std::uint8_t>(std::min(positions.size(), kMaxObjects));
  for (std::size_t i = 0; i < scene.object_count; ++i) {
    scene.p_W_O[i] = {positions[i][0], positions[i][1], positions[i][2]};
  }
  scene.event_count = 0;
  for (const sim::TaskEvent& e : monitor.events()) {
    TaskEvent event;
    event.kind = record_kind(e.kind);
    if (event.kind == TaskEventKind::none) continue;
    event.arm = e.side;
    event.object = e.object < 0 ? kNoObject : static_cast<std::uint8_t>(e.object);
    (void)scene.push(event);
  }
}

}  // namespace bodyfollow::eval
