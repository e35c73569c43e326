#pragma once
// Everything the operator display draws, as one plain value (paper Sec. III-B).
//
// The control loop fills a DisplaySnapshot each tick and hands a copy to the render thread.
// Apart from the camera image every field has a fixed size, so copying a snapshot into one
// whose camera buffer already has the capacity never allocates. Positions are in
// base_footprint (x forward, y left, z up from the floor), in metres.
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string_view>
#include <vector>

#include "bodyfollow/gui/fixed_text.hpp"

namespace bodyfollow::gui {

inline constexpr int kLidarSectors = 8;  // GUI sectors of the public baseline
inline constexpr std::size_t kMaxLaserPoints = 720;
inline constexpr std::size_t kMaxTables = 4;
inline constexpr std::size_t kMaxShelfBoards = 6;
inline constexpr std::size_t kMaxRegionPoints = 16;

struct Point2 {
  double x = 0.0;
  double y = 0.0;
};
struct Point3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

// The camera image, RGB8 rows without padding. Empty (width 0): a neutral background.
struct CameraImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3 bytes

  [[nodiscard]] bool empty() const {
    return width <= 0 || height <= 0 ||
           rgb.size() < static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3U;
  }
};

// Arm control state shown per arm (paper: "control, pause, and home statuses").
enum class ArmControl : std::uint8_t { active = 0, paused = 1, homing = 2 };
inline constexpr std::array<std::string_view, 3> kArmControlNames{"CONTROL", "PAUSE", "HOME"};

enum class GripperState : std::uint8_t { open = 0, closed = 1 };
inline constexpr std::array<std::string_view, 2> kGripperNames{"open", "closed"};

// Shoulder, elbow and wrist marker positions (see arm_markers.hpp for how FK fills them).
struct ArmMarkers {
  Point3 p_B_shoulder;
  Point3 p_B_elbow;
  Point3 p_B_wrist;
};

struct ArmDisplay {
  ArmControl control = ArmControl::paused;
  GripperState gripper = GripperState::open;
  ArmMarkers markers;
  bool elbow_near_obstacle = false;   // elbow marker red in both views
  bool end_effector_blocked = false;  // wrist marker and torso links red in both views
};
enum class Side : std::uint8_t { left = 0, right = 1 };

// Torso height as the z of torso_lift_link in base_footprint (the top of the upper body).
struct TorsoDisplay {
  double top_z = 1.016;          // m; torso_lift_joint 0.15
  double lower_limit_z = 0.866;  // m; torso_lift_joint 0 (red line)
  double upper_limit_z = 1.216;  // m; torso_lift_joint 0.35 (red line)
  int input = 0;                 // +1 up, -1 down, 0 none (red arrow)
};

enum class BaseSpeedMode : std::uint8_t { fast = 0, slow = 1 };

// A polygon in base_footprint (x, y), e.g. the purple fast region seen from the robot.
struct Polygon2 {
  std::array<Point2, kMaxRegionPoints> points{};
  std::size_t count = 0;
};

struct BaseDisplay {
  BaseSpeedMode mode = BaseSpeedMode::fast;  // green (fast) or gray (slow)
  bool inside_fast_region = true;
  Polygon2 fast_region;  // purple, in base_footprint
  // Input direction (any scale; only the direction and sign are drawn, as red arrows).
  double input_vx = 0.0;
  double input_vy = 0.0;
  double input_wz = 0.0;  // > 0 counter-clockwise seen from above
};

// Obstacles around the robot (mini-map) and nearby furniture heights (back view).
struct Surroundings {
  // Closest obstacle per LiDAR sector (m, +inf: none in range). Sector 0 is centred on +x,
  // the others follow counter-clockwise, 360/kLidarSectors degrees apart.
  std::array<double, kLidarSectors> sector_distance{
      std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
      std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
      std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
      std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  std::array<Point2, kMaxLaserPoints> laser_points{};  // base_footprint (x, y)
  std::size_t laser_point_count = 0;
  // Heights of nearby tables (yellow lines); only the ones the robot is near.
  std::array<double, kMaxTables> table_heights{};
  std::size_t table_count = 0;
  // A nearby shelf seen from behind (yellow outline): its side extent, bottom and top, and
  // the heights of its boards.
  bool shelf_near = false;
  double shelf_y_min = 0.0;
  double shelf_y_max = 0.0;
  double shelf_z_min = 0.0;
  double shelf_z_max = 0.0;
  std::array<double, kMaxShelfBoards> shelf_boards{};
  std::size_t shelf_board_count = 0;
};

// Which boundaries of the coupled-control region an end effector is past (bit flags).
enum BoundaryBit : std::uint8_t {
  kXMin = 1U << 0U,
  kXMax = 1U << 1U,
  kYMin = 1U << 2U,
  kYMax = 1U << 3U,
  kZMin = 1U << 4U,
  kZMax = 1U << 5U,
};

// The manipulation-centred control region of eqs. 4-5 (light-blue dotted lines).
struct CouplingRegion {
  bool shown = true;
  double x_min = 0.10, x_max = 0.60;
  double y_min = -0.50, y_max = 0.50;
  double z_min = 0.50, z_max = 1.00;
  std::uint8_t active = 0;  // BoundaryBit flags: drawn solid and brighter
};

// Mirrors core::ChannelMode's values without depending on the controller's types.
enum class ChannelModeDisplay : std::uint8_t { baseline = 0, coupled = 1, both = 2 };
inline constexpr std::array<std::string_view, 3> kChannelModeDisplayNames{"baseline", "coupled",
                                                                          "both"};

// Which rule moves the body now and why (from the explanation record), and per-channel modes.
struct CouplingIndicator {
  FixedText<64> rule;     // e.g. "arm -> base forward (eq. 5)"; empty: nothing coupled
  FixedText<128> reason;  // e.g. "right hand x 0.66 m > x_max 0.60 m"
  ChannelModeDisplay torso = ChannelModeDisplay::baseline;
  ChannelModeDisplay base_rotation = ChannelModeDisplay::baseline;
  ChannelModeDisplay base_forward_backward = ChannelModeDisplay::baseline;
  ChannelModeDisplay base_sideways = ChannelModeDisplay::baseline;
};

struct DisplaySnapshot {
  std::uint64_t sequence = 0;  // increases with each published snapshot
  CameraImage camera;
  std::array<ArmDisplay, 2> arms{};  // indexed by Side
  TorsoDisplay torso;
  BaseDisplay base;
  Surroundings surroundings;
  CouplingRegion region;
  CouplingIndicator indicator;
  double task_elapsed_s = 0.0;  // task timer

  [[nodiscard]] ArmDisplay& arm(Side s) { return arms[static_cast<std::size_t>(s)]; }
  [[nodiscard]] const ArmDisplay& arm(Side s) const { return arms[static_cast<std::size_t>(s)]; }
  // Wrist markers and torso links turn red when any end-effector rule blocks motion.
  [[nodiscard]] bool any_end_effector_blocked() const {
    return arms[0].end_effector_blocked || arms[1].end_effector_blocked;
  }
};

}  // namespace bodyfollow::gui
