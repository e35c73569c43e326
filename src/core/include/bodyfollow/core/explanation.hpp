#pragma once
// The explanation record: for every body command, the rule that produced it and the input
// values that rule looked at. Shown in the GUI, written in the log, compared in tests.
#include <array>
#include <cstdint>

#include "bodyfollow/core/channel_modes.hpp"
#include "bodyfollow/core/commands.hpp"
#include "bodyfollow/core/geometry.hpp"

namespace bodyfollow::core {

enum class Rule : std::uint8_t {
  none = 0,        // nothing drives the command: zero velocity, or the target held
  safe_hold,       // this tick's inputs were rejected (see StepResult::status)
  tracking_lost,   // the device is not tracked: the target is held
  headset,         // Algorithm 1, line 5: head pan/tilt from the headset
  clutch,          // Algorithm 1, line 8: target = latched EE + controller displacement
  touchpad,        // Algorithm 1, lines 13-15
  eq2_head_tilt,   // head tilt -> torso
  eq3_head_pan,    // head pan -> base rotation
  eq4_arm_height,  // end-effector z -> torso (arm in Term::arm)
  eq5_arm_reach,   // end-effector x/y -> base translation (arm, boundary in Term)
  eq6_torso_sum,   // more than one eq. 2/4 term: their saturated sum
  eq7_priority,    // several eq. 5 candidates: the priority choice backward > sideways > forward
  eq7_conflict,    // opposing sideways candidates and nothing backward: the base holds
};

// The bound a rule compared its signal with.
enum class Boundary : std::uint8_t {
  none = 0,
  upper,  // eq. 2: tilt above its upper threshold; eq. 3: pan above (turned left)
  lower,  // eq. 2: tilt below its lower threshold; eq. 3: pan below (turned right)
  x_max,
  x_min,
  y_max,
  y_min,
  z_max,
  z_min,
};

// One rule's evaluation: its input signal s, the threshold in force, its output.
struct Term {
  Rule rule = Rule::none;
  Side arm = Side::left;               // eq. 4 / eq. 5: which end effector
  Boundary boundary = Boundary::none;  // the bound crossed (none when the rule is idle)
  double signal = 0.0;                 // s: tilt, pan (rad); x, y, z (m); touchpad axis
  double threshold = 0.0;              // the bound crossed, else the nearer one
  double value = 0.0;                  // its output: m/s, rad/s, or m for a torso step
  friend bool operator==(const Term&, const Term&) = default;
};

// Why one scalar command (torso, vx, vy, wz) has its value.
struct CommandExplanation {
  Rule rule = Rule::none;          // the deciding rule
  Term cause;                      // that rule's evaluation (for eq. 6, the first nonzero term)
  double value = 0.0;              // the command's value (as in Commands)
  bool saturated = false;          // eq. 6 clipped the sum to +-v_T
  bool at_limit = false;           // stopped or cut at the torso range (torso.min/max_position)
  bool blocked = false;            // zeroed by a Perception block flag
  bool touchpad_override = false;  // mode `both`: the pressed touchpad replaced the coupling
  friend bool operator==(const CommandExplanation&, const CommandExplanation&) = default;
};

// The terms of eq. 6: eq. 2 from the head, eq. 4 from each active arm (rule none when the
// arm is not in the active set or the channel is not coupled).
struct TorsoTerms {
  Term head;
  std::array<Term, kSideCount> arms;
  double sum = 0.0;   // before saturation
  double step = 0.0;  // baseline touchpad step applied this tick, m
  friend bool operator==(const TorsoTerms&, const TorsoTerms&) = default;
};

// Eq. 5's candidates per arm, indexed by ReachIndex (value 0 when that boundary is idle).
enum class ReachIndex : std::uint8_t { x_max = 0, x_min = 1, y_max = 2, y_min = 3 };
inline constexpr std::size_t kReachBoundaries = 4;
struct ReachCandidates {
  std::array<std::array<Term, kReachBoundaries>, kSideCount> arms;
  std::uint8_t active = 0;  // how many candidates entered eq. 7's choice
  friend bool operator==(const ReachCandidates&, const ReachCandidates&) = default;
};

struct HeadExplanation {
  Rule rule = Rule::none;   // headset, tracking_lost or safe_hold
  double yaw = 0.0;         // headset yaw in O, rad (left positive)
  double elevation = 0.0;   // headset forward axis above the horizontal, rad
  double pan_mapped = 0.0;  // before clamping to head.pan_min/max
  double tilt_mapped = 0.0;
  bool pan_clamped = false;
  bool tilt_clamped = false;
  bool filtered = false;  // the low-pass filter is on
  friend bool operator==(const HeadExplanation&, const HeadExplanation&) = default;
};

enum class ArmTransition : std::uint8_t {
  none = 0,
  activated,          // grip: paused or homing -> active (controller and EE latched)
  paused,             // grip: active -> paused
  homing_started,     // menu
  homed,              // every joint within arms.home_tolerance -> paused
  homing_timed_out,   // arms.home_timeout elapsed -> paused
  tracking_lost,      // active arm's controller lost tracking: target held
  tracking_regained,  // tracking back: controller and EE latched again (no jump)
};

struct ArmExplanation {
  Rule rule = Rule::none;  // target: clutch (following), tracking_lost (held), none (held)
  ArmTransition transition = ArmTransition::none;
  bool tracked = false;          // the hand controller's tracking flag
  bool in_active_set = false;    // member of A (eqs. 6-7): active and tracked
  bool gripper_toggled = false;  // trigger press while active
  bool trigger_ignored = false;  // trigger press while not active (Algorithm 1: only active)
  Vec3 p_signal;                 // the position eqs. 4-5 read (when in A)
  friend bool operator==(const ArmExplanation&, const ArmExplanation&) = default;
};

struct Explanation {
  ChannelModes modes;       // the modes in force this tick
  double dt = 0.0;          // time step integrated, s
  bool dt_clamped = false;  // the gap since the last tick exceeded input.max_time_step
  HeadExplanation head;
  std::array<ArmExplanation, kSideCount> arms;
  CommandExplanation torso;
  TorsoTerms torso_terms;
  CommandExplanation base_vx;
  CommandExplanation base_vy;
  CommandExplanation base_wz;
  Term rotation_term;  // eq. 3's evaluation (rule none when the channel is not coupled)
  ReachCandidates reach;
  friend bool operator==(const Explanation&, const Explanation&) = default;
};

}  // namespace bodyfollow::core
