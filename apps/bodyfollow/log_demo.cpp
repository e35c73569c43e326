// The demo session: a left-hand reach to a cup on a table ahead, a grasp, a carry to the
// left and a place, with head turns and a touchpad torso step on the way (100 Hz, 12 s).
//
// The "robot" is ideal and kinematics-free: the end effector is where the controller's
// target puts it, the torso follows its target and the base integrates the commanded twist.
// The arm joints stay at the home configuration (no IK runs here), so the joint-limit and
// singularity measures of a demo log describe that configuration only. The scene is laid out
// from a first, unrecorded pass so the scripted hand really reaches the cup and the target.
#include "log_demo.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "bodyfollow/config/yaml_writer.hpp"
#include "bodyfollow/core/controller.hpp"
#include "bodyfollow/eval/session_log.hpp"

namespace bodyfollow::app {
namespace {

using core::Side;

constexpr double kPeriod = 0.01;
constexpr int kTicks = 1200;
constexpr int kGraspTick = 500;  // 5 s
constexpr int kPlaceTick = 950;  // 9.5 s
constexpr int kCompleteTick = 1000;

core::Quat yaw_pitch(double yaw, double pitch) {
  // Rz(yaw) * Ry(pitch), written out (pitch positive looks down, as the headset reports).
  const double cy = std::cos(yaw / 2), sy = std::sin(yaw / 2);
  const double cp = std::cos(pitch / 2), sp = std::sin(pitch / 2);
  return {cy * cp, -sy * sp, cy * sp, sy * cp};
}

// The operator's script at tick k.
void operator_at(int k, core::OperatorInput& in, const core::HeadConfig& head) {
  const double t = k * kPeriod;
  const double pitch = head.pitch_offset;  // gaze maps to head tilt 0
  double yaw = 0.0;
  if (t > 1.0 && t < 2.5) yaw = 0.8 * std::sin((t - 1.0) / 1.5 * 3.14159265358979);  // look left
  in.headset.tracked = true;
  in.headset.R_O_H = yaw_pitch(yaw, -pitch);
  for (const Side side : core::kSides) {
    core::HandController& h = in.hands[core::index(side)];
    h.tracked = true;
    h.X_O_C.p = {0.3, side == Side::left ? 0.2 : -0.2, 1.0};
    h.grip = false;
    h.trigger = false;
    h.touchpad = {};
  }
  core::HandController& left = in.hands[0];
  left.grip = k == 100 || k == 101;  // activate at 1 s
  // Reach forward 0.55 m between 2.5 s and 5 s, then carry 0.45 m to the left by 9 s.
  const double reach = std::clamp((t - 2.5) / 2.5, 0.0, 1.0) * 0.55;
  const double carry = std::clamp((t - 5.5) / 3.5, 0.0, 1.0) * 0.45;
  left.X_O_C.p.x += reach;
  left.X_O_C.p.y += carry;
  left.trigger = k == kGraspTick || k == kPlaceTick;  // close, then open the gripper
  // A right-touchpad torso step up at 10.5 s.
  if (k >= 1050 && k < 1060) in.hands[1].touchpad = {0.0, 0.9, true};
}

struct Pass {
  std::array<core::Vec3, 2> p_W_EE_at_events{};  // left EE in W at the grasp and place ticks
};

// Runs the script; records into `writer` when given, with the cup starting at `cup`.
Pass run(const config::AppConfig& app, eval::SessionWriter* writer, const core::Vec3& cup) {
  core::Controller controller(app.controller);
  core::OperatorInput input;
  core::RobotState robot;
  robot.torso = 0.15;
  const std::array<core::Vec3, 2> home{core::Vec3{0.174, 0.221, 0.691},
                                       core::Vec3{0.173, -0.218, 0.691}};
  for (const Side side : core::kSides) {
    robot.arms[core::index(side)].q = app.controller.arms.home;
    robot.arms[core::index(side)].X_B_EE.p = home[core::index(side)];
  }
  core::Perception perception;
  eval::TickRecord record;
  Pass pass;
  bool held = false;
  core::Vec3 object = cup;
  for (int k = 0; k < kTicks; ++k) {
    const double t = k * kPeriod;
    operator_at(k, input, app.controller.head);
    const core::StepResult result = controller.step(input, robot, perception, t);

    record.t = t;
    record.input = input;
    record.robot = robot;
    record.perception = perception;
    record.result = result;
    record.base_twist = result.commands.base;
    record.joint_targets = {};
    record.joint_targets[core::port_joint::torso] = result.commands.torso.position;
    record.joint_targets[core::port_joint::head_pan] = result.commands.head.pan;
    record.joint_targets[core::port_joint::head_tilt] = result.commands.head.tilt;
    // Scene: W is odom. EE in W from the base pose and X_B_EE.
    const core::BaseOdometry& odo = robot.odometry;
    const double c = std::cos(odo.yaw), s = std::sin(odo.yaw);
    record.scene = {};
    record.scene.X_W_B.p = {odo.x, odo.y, 0.0};
    record.scene.X_W_B.q = {std::cos(odo.yaw / 2), 0.0, 0.0, std::sin(odo.yaw / 2)};
    for (const Side side : core::kSides) {
      const core::Vec3& p = robot.arms[core::index(side)].X_B_EE.p;
      record.scene.p_W_EE[core::index(side)] = {odo.x + c * p.x - s * p.y,
                                                odo.y + s * p.x + c * p.y, p.z};
    }
    if (held) object = record.scene.p_W_EE[0];
    record.scene.object_count = 1;
    record.scene.p_W_O[0] = object;
    if (k == kGraspTick) {
      held = true;
      pass.p_W_EE_at_events[0] = record.scene.p_W_EE[0];
      record.scene.push({eval::TaskEventKind::grasp, Side::left, 0});
    }
    if (k == kPlaceTick) {
      held = false;
      pass.p_W_EE_at_events[1] = record.scene.p_W_EE[0];
      record.scene.push({eval::TaskEventKind::release, Side::left, 0});
      record.scene.push({eval::TaskEventKind::place, Side::left, 0});
    }
    if (k == kCompleteTick) record.scene.push({eval::TaskEventKind::task_complete, Side::left, 0});
    if (writer != nullptr) (void)writer->write(record);

    // The ideal robot moves for the next tick.
    const core::Commands& cmd = result.commands;
    if (cmd.targets_valid) {
      robot.torso = cmd.torso.position;
      robot.head_pan = cmd.head.pan;
      robot.head_tilt = cmd.head.tilt;
      for (const Side side : core::kSides) {
        const core::ArmCommand& arm = cmd.arms[core::index(side)];
        if (arm.mode == core::ArmMode::active) {
          robot.arms[core::index(side)].X_B_EE = arm.X_B_EE_target;
        }
      }
    }
    core::BaseOdometry& o = robot.odometry;
    o.x += kPeriod * (c * cmd.base.vx - s * cmd.base.vy);
    o.y += kPeriod * (s * cmd.base.vx + c * cmd.base.vy);
    o.yaw += kPeriod * cmd.base.wz;
    o.vx = cmd.base.vx;
    o.vy = cmd.base.vy;
    o.wz = cmd.base.wz;
  }
  return pass;
}

}  // namespace

DemoSummary record_demo_session(const std::filesystem::path& path,
                                const config::AppConfig& config_in,
                                const std::filesystem::path& urdf) {
  // Every channel in mode `both`: coupled control drives, a pressed touchpad overrides.
  config::AppConfig app = config_in;
  app.controller.modes = core::all_channels(core::ChannelMode::both);
  // First pass: where the scripted hand is at the grasp and the place.
  const Pass layout = run(app, nullptr, {});
  core::Vec3 cup = layout.p_W_EE_at_events[0];
  cup.z -= 0.02;  // the cup's centre just below the grasp frame
  const core::Vec3 target = layout.p_W_EE_at_events[1];

  eval::SessionMeta meta;
  meta.participant = "demo";
  meta.task = "demo: reach, grasp, carry left, place";
  meta.interface = "both";
  meta.modes = app.controller.modes;
  meta.seed = 0;
  meta.config_yaml = config::to_yaml(app);
  meta.config_hash = eval::config_hash(meta.config_yaml);
  meta.software_version = std::string(eval::software_version());
  meta.urdf = urdf.string();
  meta.objects = {{"cup", {target.x, target.y, target.z - 0.02}, {0.2, 0.2, 0.1}}};
  DemoSummary summary;
  {
    eval::SessionWriter writer(path, meta);
    (void)run(app, &writer, cup);
    writer.flush();
    summary.dropped = writer.stats().dropped;
  }
  summary.ticks = kTicks;
  return summary;
}

}  // namespace bodyfollow::app
