#pragma once
// The study's measures (paper, Sec. IV), computed by one function for every session, human
// or simulated: task completion time, object manipulation time per action, button presses per
// channel and direction, joint-limit and singularity events per arm, and the time coupled
// control and the touchpad drove each channel by direction. docs/measures.md defines each.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "bodyfollow/config/measures_config.hpp"
#include "bodyfollow/core/robot_state.hpp"
#include "bodyfollow/eval/session_meta.hpp"
#include "bodyfollow/eval/tick_record.hpp"
#include "bodyfollow/kinematics/chain.hpp"
#include "bodyfollow/kinematics/robot_model.hpp"

namespace bodyfollow::eval {

// Body-channel directions: base forward, backward, sideways, rotation; torso up, down.
enum class Direction : std::uint8_t { F = 0, B, S, R, U, D };
inline constexpr std::size_t kDirectionCount = 6;
inline constexpr std::array<const char*, kDirectionCount> kDirectionNames{"F", "B", "S",
                                                                          "R", "U", "D"};
using DirectionSeconds = std::array<double, kDirectionCount>;  // s, indexed by Direction

// Condition number and joint-limit margin of each arm, from the robot model (chains left_arm
// and right_arm: torso_lift_link to the arm tool link, the 7 arm joints).
class ArmModel {
 public:
  explicit ArmModel(const kinematics::RobotModel& model);
  [[nodiscard]] double condition(core::Side side, const core::ArmJoints& q) const;
  // Whether any joint is within `margin` of a limit (continuous joints have none).
  [[nodiscard]] bool near_limit(core::Side side, const core::ArmJoints& q, double margin) const;

 private:
  std::array<kinematics::Chain, core::kSideCount> chains_;
};

struct ManipulationAction {
  TaskEventKind kind = TaskEventKind::grasp;  // grasp or place
  core::Side arm = core::Side::left;
  std::uint8_t object = kNoObject;
  double t_event = 0.0;   // s, session time (from the first record)
  double t_enter = 0.0;   // s, when the end effector last entered the region (NaN: not inside)
  double duration = 0.0;  // t_event - t_enter (NaN when the EE was not inside at the event)
};

struct PressCounts {
  // [side][button]: grip, menu, trigger, touchpad (Button order).
  std::array<std::array<int, 4>, core::kSideCount> by_button{};
  std::array<int, kDirectionCount> by_direction{};  // touchpad presses by body direction
  int total = 0;
};

struct ArmEvents {
  int joint_limit_events = 0;
  int singularity_events = 0;
  double max_condition = 0.0;
};

struct Measures {
  std::size_t ticks = 0;
  double duration = 0.0;  // s, last record's t - first record's t
  bool completed = false;
  double completion_time = 0.0;  // s from the first record to task_complete (NaN if none)
  std::vector<ManipulationAction> actions;
  PressCounts presses;
  std::array<ArmEvents, core::kSideCount> arms{};
  DirectionSeconds coupled{};   // time coupled control drove each direction
  DirectionSeconds touchpad{};  // time the touchpad drove each direction
};

[[nodiscard]] Measures compute_measures(const SessionMeta& meta,
                                        std::span<const TickRecord> records,
                                        const config::MeasuresConfig& config, const ArmModel& arms);

// The per-session summary as (column, value) in a fixed order: the CSV columns and the rows
// of the table `bodyfollow metrics` prints. Values are text ("NaN" for undefined).
[[nodiscard]] std::vector<std::pair<std::string, std::string>> summary_columns(const Measures& m);

}  // namespace bodyfollow::eval
