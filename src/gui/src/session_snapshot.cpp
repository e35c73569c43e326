#include "bodyfollow/gui/session_snapshot.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "bodyfollow/core/names.hpp"

namespace bodyfollow::gui {
namespace {

constexpr double kPi = 3.14159265358979323846;

ChannelModeDisplay display_mode(core::ChannelMode mode) {
  return static_cast<ChannelModeDisplay>(static_cast<std::uint8_t>(mode));
}

int sign(double x) {
  return x > 0.0 ? 1 : (x < 0.0 ? -1 : 0);
}

// Which of eqs. 2-7 a rule is, for the indicator.
const char* equation(core::Rule rule) {
  switch (rule) {
    case core::Rule::eq2_head_tilt:
      return "eq. 2";
    case core::Rule::eq3_head_pan:
      return "eq. 3";
    case core::Rule::eq4_arm_height:
      return "eq. 4";
    case core::Rule::eq5_arm_reach:
      return "eq. 5";
    case core::Rule::eq6_torso_sum:
      return "eq. 6";
    case core::Rule::eq7_priority:
      return "eq. 7";
    case core::Rule::eq7_conflict:
      return "eq. 7";
    default:
      return nullptr;
  }
}

const char* channel_motion(const char* channel, double value) {
  if (channel[0] == 't') return value > 0 ? "torso up" : "torso down";
  if (channel[0] == 'x') return value > 0 ? "base forward" : "base backward";
  if (channel[0] == 'y') return value > 0 ? "base left" : "base right";
  return value > 0 ? "base turn left" : "base turn right";
}

const char* source(const core::Term& term) {
  switch (term.rule) {
    case core::Rule::eq2_head_tilt:
      return "head tilt";
    case core::Rule::eq3_head_pan:
      return "head pan";
    default:
      return term.arm == core::Side::left ? "left hand" : "right hand";
  }
}

const char* axis(core::Boundary b) {
  switch (b) {
    case core::Boundary::x_max:
    case core::Boundary::x_min:
      return "x";
    case core::Boundary::y_max:
    case core::Boundary::y_min:
      return "y";
    case core::Boundary::z_max:
    case core::Boundary::z_min:
      return "z";
    default:
      return "";
  }
}

}  // namespace

void describe_coupling(const core::Explanation& why, CouplingIndicator& out) {
  out.rule.assign("");
  out.reason.assign("");
  out.torso = display_mode(why.modes.torso);
  out.base_rotation = display_mode(why.modes.base_rotation);
  out.base_forward_backward = display_mode(why.modes.base_forward_backward);
  out.base_sideways = display_mode(why.modes.base_sideways);
  const std::array<std::pair<const char*, const core::CommandExplanation*>, 4> channels{
      {{"t", &why.torso}, {"x", &why.base_vx}, {"y", &why.base_vy}, {"w", &why.base_wz}}};
  for (const auto& [channel, command] : channels) {
    const char* eq = equation(command->rule);
    if (eq == nullptr || command->value == 0.0) continue;
    const core::Term& cause = command->cause;
    char text[128];
    std::snprintf(text, sizeof text, "%s -> %s (%s)", source(cause),
                  channel_motion(channel, command->value), eq);
    out.rule.assign(text);
    const bool upper =
        cause.boundary == core::Boundary::upper || cause.boundary == core::Boundary::x_max ||
        cause.boundary == core::Boundary::y_max || cause.boundary == core::Boundary::z_max;
    const bool angle =
        cause.rule == core::Rule::eq2_head_tilt || cause.rule == core::Rule::eq3_head_pan;
    if (angle) {
      std::snprintf(text, sizeof text, "%s %.2f rad %s %.2f rad", source(cause), cause.signal,
                    upper ? ">" : "<", cause.threshold);
    } else {
      const std::string_view bound = core::to_string(cause.boundary);
      std::snprintf(text, sizeof text, "%s %s %.2f m %s %.*s %.2f m", source(cause),
                    axis(cause.boundary), cause.signal, upper ? ">" : "<",
                    static_cast<int>(bound.size()), bound.data(), cause.threshold);
    }
    out.reason.assign(text);
    return;
  }
}

SessionSnapshotBuilder::SessionSnapshotBuilder(const kinematics::RobotModel& model)
    : markers_(model) {
  const char* links[2] = {"base_front_laser_link", "base_rear_laser_link"};
  for (std::size_t i = 0; i < 2; ++i) {
    const kinematics::Chain chain = model.chain("base_footprint", links[i]);
    chain.forward(kinematics::JointVector(0), X_B_laser_[i]);
  }
}

void SessionSnapshotBuilder::fill(const core::RobotState& robot, const core::StepResult& step,
                                  const core::Perception& perception,
                                  const core::ControllerConfig& config,
                                  DisplaySnapshot& out) const {
  const core::Commands& commands = step.commands;
  for (const core::Side side : core::kSides) {
    const std::size_t s = core::index(side);
    ArmDisplay& arm = out.arms[s];
    switch (commands.arms[s].mode) {
      case core::ArmMode::active:
        arm.control = ArmControl::active;
        break;
      case core::ArmMode::homing:
        arm.control = ArmControl::homing;
        break;
      default:
        arm.control = ArmControl::paused;
        break;
    }
    arm.gripper = commands.arms[s].gripper == core::GripperCommand::closed ? GripperState::closed
                                                                           : GripperState::open;
    arm.markers = markers_.markers(static_cast<Side>(s), robot.torso, robot.arms[s].q);
  }
  out.torso.top_z = markers_.torso_top_z(robot.torso);
  out.torso.lower_limit_z = markers_.torso_top_z(config.torso.min_position);
  out.torso.upper_limit_z = markers_.torso_top_z(config.torso.max_position);
  out.torso.input = sign(commands.torso.velocity) != 0 ? sign(commands.torso.velocity)
                                                       : sign(step.explanation.torso_terms.step);
  out.base.mode =
      perception.base_mode == core::BaseSpeedMode::slow ? BaseSpeedMode::slow : BaseSpeedMode::fast;
  out.base.input_vx = commands.base.vx;
  out.base.input_vy = commands.base.vy;
  out.base.input_wz = commands.base.wz;

  const core::ManipulationCouplingConfig& region = config.manipulation_coupling;
  out.region.x_min = region.x_min;
  out.region.x_max = region.x_max;
  out.region.y_min = region.y_min;
  out.region.y_max = region.y_max;
  out.region.z_min = region.z_min;
  out.region.z_max = region.z_max;
  out.region.active = 0;
  for (const core::ArmExplanation& arm : step.explanation.arms) {
    if (!arm.in_active_set) continue;
    const core::Vec3& p = arm.p_signal;
    if (p.x < region.x_min) out.region.active |= kXMin;
    if (p.x > region.x_max) out.region.active |= kXMax;
    if (p.y < region.y_min) out.region.active |= kYMin;
    if (p.y > region.y_max) out.region.active |= kYMax;
    if (p.z < region.z_min) out.region.active |= kZMin;
    if (p.z > region.z_max) out.region.active |= kZMax;
  }
  describe_coupling(step.explanation, out.indicator);
}

void SessionSnapshotBuilder::set_lasers(const core::LaserScan& front, const core::LaserScan& rear,
                                        double max_range, DisplaySnapshot& out) const {
  Surroundings& near = out.surroundings;
  near.laser_point_count = 0;
  near.sector_distance.fill(std::numeric_limits<double>::infinity());
  const double width = 2.0 * kPi / kLidarSectors;
  const std::array<const core::LaserScan*, 2> scans{&front, &rear};
  for (std::size_t k = 0; k < 2; ++k) {
    const core::LaserScan& scan = *scans[k];
    const std::size_t n = scan.ranges.size();
    // Keep at most half the mini-map's points per laser, evenly spread.
    const std::size_t stride = n / (kMaxLaserPoints / 2) + 1;
    for (std::size_t i = 0; i < n; ++i) {
      const double r = scan.ranges[i];
      if (!std::isfinite(r) || r > max_range) continue;
      const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
      const Eigen::Vector3d p =
          X_B_laser_[k] * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0);
      double phi = std::atan2(p.y(), p.x()) + 0.5 * width;
      if (phi < 0) phi += 2.0 * kPi;
      const auto sector = static_cast<std::size_t>(phi / width) % kLidarSectors;
      near.sector_distance[sector] =
          std::min(near.sector_distance[sector], std::hypot(p.x(), p.y()));
      if (i % stride == 0 && near.laser_point_count < kMaxLaserPoints) {
        near.laser_points[near.laser_point_count++] = {p.x(), p.y()};
      }
    }
  }
}

void PortSensors::read_into(core::RobotPort& port, const SessionSnapshotBuilder& builder,
                            DisplaySnapshot& out) {
  if (port.read_head_camera(camera_) == core::PortStatus::ok) {
    out.camera.width = camera_.width;
    out.camera.height = camera_.height;
    out.camera.rgb = camera_.rgb;
  }
  if (port.read_laser(core::LaserId::front, front_) != core::PortStatus::unavailable &&
      port.read_laser(core::LaserId::rear, rear_) != core::PortStatus::unavailable) {
    builder.set_lasers(front_, rear_, 3.0, out);
  }
}

}  // namespace bodyfollow::gui
