#include "bodyfollow/gui/example_states.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace bodyfollow::gui {
namespace {

// Arm joint values (rad), arm_1 .. arm_7. The home pose is the one of the public baseline's
// robot (`bodyfollow robot fk` example); the others were picked to put a hand where each
// state needs it (checked by the tests through the marker positions).
constexpr ArmJoints kHome{-1.1, 1.4679, 2.714, 1.7095, -1.5708, 1.3898, 0.0};
constexpr ArmJoints kReachForward{1.23, -0.53, 2.41, 0.58, 1.53, -1.13, 0.0};
constexpr ArmJoints kReachLow{0.79, 1.35, 1.07, 2.13, -1.27, -0.88, 0.0};
constexpr ArmJoints kElbowOut{0.26, -0.41, 1.36, 2.27, 1.95, 0.78, 0.0};

constexpr double kTorsoLift = 0.15;  // m

Polygon2 box_region(double x0, double x1, double y0, double y1) {
  Polygon2 p;
  p.points[0] = {x0, y0};
  p.points[1] = {x1, y0};
  p.points[2] = {x1, y1};
  p.points[3] = {x0, y1};
  p.count = 4;
  return p;
}

// A straight wall or table edge as laser points, from a to b.
void add_edge(Surroundings& near, Point2 a, Point2 b, int points) {
  for (int i = 0; i < points && near.laser_point_count < kMaxLaserPoints; ++i) {
    const double t = points == 1 ? 0.0 : static_cast<double>(i) / (points - 1);
    near.laser_points[near.laser_point_count++] = {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
  }
}

// Closest laser point per sector (sector 0 centred on +x, counter-clockwise).
void sectors_from_points(Surroundings& near) {
  near.sector_distance.fill(std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < near.laser_point_count; ++i) {
    const Point2 p = near.laser_points[i];
    const double width = 2.0 * 3.14159265358979323846 / kLidarSectors;
    double phi = std::atan2(p.y, p.x) + 0.5 * width;
    if (phi < 0) phi += 2.0 * 3.14159265358979323846;
    const auto s = static_cast<std::size_t>(phi / width) % kLidarSectors;
    near.sector_distance[s] = std::min(near.sector_distance[s], std::hypot(p.x, p.y));
  }
}

void set_arms(DisplaySnapshot& s, const ArmMarkerKinematics& k, const ArmJoints& left,
              const ArmJoints& right) {
  s.arm(Side::left).markers = k.markers(Side::left, kTorsoLift, left);
  s.arm(Side::right).markers = k.markers(Side::right, kTorsoLift, right);
  s.torso.top_z = k.torso_top_z(kTorsoLift);
  s.torso.lower_limit_z = k.torso_top_z(k.torso_lift_lower());
  s.torso.upper_limit_z = k.torso_top_z(k.torso_lift_upper());
}

void all_channels(CouplingIndicator& ind, ChannelModeDisplay mode) {
  ind.torso = ind.base_rotation = ind.base_forward_backward = ind.base_sideways = mode;
}

DisplaySnapshot common(const ArmMarkerKinematics& k) {
  DisplaySnapshot s;
  s.camera = synthetic_camera_image(640, 480);
  set_arms(s, k, kHome, kHome);
  s.arm(Side::left).control = ArmControl::active;
  s.arm(Side::right).control = ArmControl::active;
  // An open room: walls ahead and to the right.
  add_edge(s.surroundings, {1.1, -1.2}, {1.1, 1.2}, 140);
  add_edge(s.surroundings, {-1.2, -1.05}, {1.1, -1.05}, 140);
  sectors_from_points(s.surroundings);
  s.base.fast_region = box_region(-0.9, 0.8, -0.8, 0.9);
  s.base.mode = BaseSpeedMode::fast;
  s.base.inside_fast_region = true;
  return s;
}

char* format_reason(char (&buffer)[128], const char* format, double a, double b) {
  std::snprintf(buffer, sizeof buffer, format, a, b);
  return buffer;
}

}  // namespace

std::optional<ExampleState> find_example_state(std::string_view name) {
  for (std::size_t i = 0; i < kExampleStateNames.size(); ++i) {
    if (kExampleStateNames[i] == name) return static_cast<ExampleState>(i);
  }
  return std::nullopt;
}

DisplaySnapshot example_snapshot(ExampleState state, const ArmMarkerKinematics& k) {
  DisplaySnapshot s = common(k);
  char reason[128];
  switch (state) {
    case ExampleState::baseline_touchpad:
      all_channels(s.indicator, ChannelModeDisplay::baseline);
      s.indicator.reason = "Baseline: left touchpad drives the base, right touchpad the torso";
      s.base.input_vx = 1.0;  // left touchpad forward-left
      s.base.input_vy = 0.6;
      s.torso.input = +1;  // right touchpad up
      s.arm(Side::right).control = ArmControl::paused;
      s.arm(Side::right).gripper = GripperState::closed;
      s.task_elapsed_s = 42.0;
      break;
    case ExampleState::coupled_boundary: {
      all_channels(s.indicator, ChannelModeDisplay::coupled);
      s.indicator.base_rotation = ChannelModeDisplay::both;
      set_arms(s, k, kHome, kReachForward);
      const Point3 ee = k.end_effector(Side::right, kTorsoLift, kReachForward);
      s.region.active = kXMax;
      s.base.input_vx = 1.0;  // eq. 5: the base follows forward
      s.indicator.rule = "right hand -> base forward (eq. 5)";
      s.indicator.reason =
          format_reason(reason, "right end effector x %.2f m > x_max %.2f m: base drives forward",
                        ee.x, s.region.x_max);
      s.task_elapsed_s = 97.0;
      break;
    }
    case ExampleState::slow_near_table: {
      all_channels(s.indicator, ChannelModeDisplay::coupled);
      s.surroundings = {};
      // A table 0.40 m ahead (0.75 m high), a wall behind-left.
      add_edge(s.surroundings, {0.40, -0.6}, {0.40, 0.6}, 90);
      add_edge(s.surroundings, {0.40, 0.6}, {1.2, 0.6}, 50);
      add_edge(s.surroundings, {-1.2, 1.1}, {0.3, 1.1}, 90);
      sectors_from_points(s.surroundings);
      s.surroundings.table_heights[0] = 0.75;
      s.surroundings.table_count = 1;
      s.base.mode = BaseSpeedMode::slow;
      s.base.inside_fast_region = false;
      s.base.fast_region = box_region(-2.6, -0.7, -1.0, 0.8);  // the open centre is behind
      s.base.input_wz = 1.0;  // eq. 3: the head pans left past its threshold
      s.indicator.base_rotation = ChannelModeDisplay::coupled;
      s.indicator.rule = "head pan -> base rotation (eq. 3)";
      s.indicator.reason = format_reason(
          reason, "head pan %.2f rad > %.2f rad (0.5 x pan limit); slow mode near the table", 0.71,
          0.62);
      s.task_elapsed_s = 154.0;
      break;
    }
    case ExampleState::elbow_alert: {
      all_channels(s.indicator, ChannelModeDisplay::coupled);
      set_arms(s, k, kElbowOut, kHome);
      s.surroundings = {};
      add_edge(s.surroundings, {-0.4, 0.62}, {0.7, 0.62}, 90);  // shelf side, on the left
      add_edge(s.surroundings, {1.3, -1.4}, {1.3, 0.62}, 110);
      sectors_from_points(s.surroundings);
      s.surroundings.shelf_near = true;
      s.surroundings.shelf_y_min = 0.62;
      s.surroundings.shelf_y_max = 1.10;
      s.surroundings.shelf_z_min = 0.05;
      s.surroundings.shelf_z_max = 1.45;
      s.surroundings.shelf_boards = {0.45, 0.85, 1.25};
      s.surroundings.shelf_board_count = 3;
      s.base.mode = BaseSpeedMode::slow;
      s.base.inside_fast_region = false;
      s.base.fast_region = box_region(-2.0, 0.6, -1.8, -0.2);
      s.arm(Side::left).elbow_near_obstacle = true;
      s.arm(Side::left).control = ArmControl::paused;  // the elbow rule pauses the arm
      s.indicator.reason = "Left elbow near the shelf: left arm control paused";
      s.task_elapsed_s = 211.0;
      break;
    }
    case ExampleState::end_effector_block: {
      all_channels(s.indicator, ChannelModeDisplay::coupled);
      set_arms(s, k, kHome, kReachLow);
      const Point3 ee = k.end_effector(Side::right, kTorsoLift, kReachLow);
      s.surroundings = {};
      add_edge(s.surroundings, {0.55, -0.7}, {0.55, 0.5}, 100);
      sectors_from_points(s.surroundings);
      s.surroundings.table_heights[0] = 0.75;
      s.surroundings.table_count = 1;
      s.base.mode = BaseSpeedMode::slow;
      s.base.inside_fast_region = false;
      s.base.fast_region = box_region(-2.4, -0.6, -1.0, 0.8);
      s.arm(Side::right).end_effector_blocked = true;
      s.indicator.rule = "end-effector rule: base forward off";
      s.indicator.reason = format_reason(
          reason, "Right hand z %.2f m under the table top %.2f m: base forward blocked", ee.z,
          0.75);
      s.task_elapsed_s = 305.0;
      break;
    }
  }
  return s;
}

CameraImage synthetic_camera_image(int width, int height) {
  CameraImage image;
  image.width = width;
  image.height = height;
  image.rgb.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3U);
  const int horizon = height * 11 / 20;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      double r, g, b;
      if (y < horizon) {  // wall: a soft vertical gradient
        const double t = static_cast<double>(y) / horizon;
        r = 150 + 40 * t;
        g = 160 + 35 * t;
        b = 170 + 25 * t;
      } else {  // floor: wooden stripes
        const double stripe = ((x / 48 + (y - horizon) / 40) % 2 == 0) ? 0.0 : 12.0;
        r = 120 + stripe;
        g = 92 + stripe * 0.8;
        b = 64 + stripe * 0.5;
      }
      // A table in the middle distance.
      const bool top = y > horizon - height / 12 && y < horizon - height / 16 && x > width / 4 &&
                       x < width * 3 / 4;
      const bool leg = y >= horizon - height / 16 && y < horizon + height / 8 &&
                       (std::abs(x - width * 2 / 7) < 5 || std::abs(x - width * 5 / 7) < 5);
      if (top || leg) {
        r = 90;
        g = 60;
        b = 40;
      }
      const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                             static_cast<std::size_t>(x)) *
                            3U;
      image.rgb[i] = static_cast<std::uint8_t>(r);
      image.rgb[i + 1] = static_cast<std::uint8_t>(g);
      image.rgb[i + 2] = static_cast<std::uint8_t>(b);
    }
  }
  return image;
}

}  // namespace bodyfollow::gui
