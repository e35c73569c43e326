#pragma once
// The safety layer's record of one tick: every rule that changed a command, on what, with
// the values it compared. The GUI reads `alerts`; the log writes the whole record.
#include <array>
#include <cstdint>
#include <limits>

#include "bodyfollow/core/commands.hpp"
#include "bodyfollow/core/geometry.hpp"
#include "bodyfollow/core/perception.hpp"
#include "bodyfollow/core/robot_state.hpp"
#include "bodyfollow/core/safety_world.hpp"

namespace bodyfollow::core {

// A clearance with nothing to measure it to.
inline constexpr double kNoObstacle = std::numeric_limits<double>::infinity();

enum class WatchdogState : std::uint8_t {
  fresh = 0,
  stale,           // age above watchdog.timeout
  never_received,  // no operator input yet
  bad_time,        // a time is non-finite, or the arrival is later than now
};

struct WatchdogReport {
  WatchdogState state = WatchdogState::never_received;
  double age = 0.0;      // now - last_arrival, s
  bool tripped = false;  // fresh last tick, not fresh now
  bool resumed = false;  // not fresh last tick, fresh now (the clutch re-latches: no jump)
  friend bool operator==(const WatchdogReport&, const WatchdogReport&) = default;
};

struct SpeedModeReport {
  BaseSpeedMode mode = BaseSpeedMode::slow;
  bool region_known = false;
  double inside_by = 0.0;  // signed distance of the base centre inside the fast region, m
  friend bool operator==(const SpeedModeReport&, const SpeedModeReport&) = default;
};

enum class ObstacleSource : std::uint8_t { none = 0, furniture, laser };

// Base damping from the laser points (stage 2) and caps.
struct BaseSafetyReport {
  BaseTwist requested;           // the controller's twist
  BaseTwist commanded;           // after the safety layer
  bool zeroed_watchdog = false;  // input stale: all zero
  bool zeroed_world = false;     // the world summary was invalid: all zero
  bool capped = false;           // a component was above max_linear/angular_speed
  bool blocked = false;          // a Perception block flag zeroed a component (belt and braces)
  bool damped = false;           // a component toward an obstacle was reduced
  bool stopped = false;          // ... to zero (an obstacle at or inside stop_distance)
  bool fallback = false;         // the constraints could not all be met: translation zeroed
  double nearest_clearance = kNoObstacle;  // m from the footprint, +inf when no valid point
  PlanarPoint nearest_point_B;             // that laser point
  std::uint32_t points_used = 0;
  std::uint32_t points_ignored = 0;  // non-finite or inside the footprint
  friend bool operator==(const BaseSafetyReport&, const BaseSafetyReport&) = default;
};

struct ElbowReport {
  bool alert = false;
  ObstacleSource source = ObstacleSource::none;
  int index = -1;                  // furniture index or laser point index
  double clearance = kNoObstacle;  // m
  friend bool operator==(const ElbowReport&, const ElbowReport&) = default;
};

enum class EndEffectorContact : std::uint8_t {
  none = 0,
  above_top,   // above a top and close: no motion down
  below_edge,  // below a top, beside the box: no motion toward it
  under,       // below the box's bottom (a shelf board): no motion up
  inside,      // already inside the box: no motion deeper
};

struct EndEffectorReport {
  bool alert = false;  // the wrist is shown red
  EndEffectorContact contact = EndEffectorContact::none;
  int box = -1;
  double clearance = kNoObstacle;  // m to that box
  Vec3 toward_W;                   // unit direction from the end effector toward the box, in W
  double removed = 0.0;            // m of target displacement toward the obstacle removed (stage 2)
  friend bool operator==(const EndEffectorReport&, const EndEffectorReport&) = default;
};

enum class ArmHold : std::uint8_t {
  none = 0,
  watchdog,    // operator input stale
  elbow,       // elbow alert
  world,       // world summary invalid
  bad_target,  // the IK's target was not finite: previous target kept
};

struct SingularityReport {
  double condition = 0.0;         // at the measured joints
  double condition_target = 0.0;  // at the proposed joints (NaN when unknown)
  double scale = 1.0;             // factor on this arm's joint steps (1 free, 0 halted)
  bool leaving = false;           // the step lowers the condition number: not slowed
  friend bool operator==(const SingularityReport&, const SingularityReport&) = default;
};

// Bit j set: joint j (0-based) was changed by that rule.
struct JointLimitFlags {
  std::uint16_t position = 0;  // clamped into limits minus margin
  std::uint16_t velocity = 0;  // step cut to velocity limit x dt
  std::uint16_t step = 0;      // step cut to the per-tick maximum
  friend bool operator==(const JointLimitFlags&, const JointLimitFlags&) = default;
};

struct ArmSafetyReport {
  ElbowReport elbow;
  EndEffectorReport end_effector;
  ArmHold hold = ArmHold::none;
  SingularityReport singularity;
  JointLimitFlags joints;
  friend bool operator==(const ArmSafetyReport&, const ArmSafetyReport&) = default;
};

struct TorsoSafetyReport {
  bool held = false;          // watchdog or invalid world: velocity zero, position held
  bool down_blocked = false;  // an end effector above and close to a top
  JointLimitFlags joint;      // bit 0
  friend bool operator==(const TorsoSafetyReport&, const TorsoSafetyReport&) = default;
};

// What the operator display shows (paper Sec. III-B/C and the fig. "collision").
struct SafetyAlerts {
  bool input_stale = false;                 // watchdog
  bool slow_mode = false;                   // base grey
  bool base_obstacle = false;               // an obstacle within warning_distance (red)
  std::array<bool, kSideCount> elbow{};     // elbow joint red, arm held
  std::array<bool, kSideCount> wrist{};     // wrist red: end-effector motion filtered
  bool torso = false;                       // torso links red: lowering blocked
  std::array<bool, kSideCount> singular{};  // arm slowed or halted by its condition number
  friend bool operator==(const SafetyAlerts&, const SafetyAlerts&) = default;
};

struct SafetyReport {
  bool world_valid = true;
  WatchdogReport watchdog;
  SpeedModeReport speed;
  MotionBlocks blocks;  // what stage 1 put in Perception
  BaseSafetyReport base;
  std::array<ArmSafetyReport, kSideCount> arms;
  TorsoSafetyReport torso;
  JointLimitFlags head;  // bit 0 pan, bit 1 tilt
  JointLimitFlags fingers;
  bool joints_held = false;  // stage 3 had no valid reference: nothing to send
  SafetyAlerts alerts;
  friend bool operator==(const SafetyReport&, const SafetyReport&) = default;
};

}  // namespace bodyfollow::core
