#pragma once
// A scripted (non-human) operator for the demo and tests: it moves one object from where it
// stands to a place point through the same OperatorInput a headset and two controllers
// give, closing the loop on what it sees each tick (the robot state and the object's
// position), as a person watching the display would.
//
// The plan, one waypoint at a time for the chosen hand, in the world frame: look at the
// object, press grip (the arm becomes active), pre-grasp in front of the object, grasp
// pose, trigger (close), lift, pull back out of the furniture, carry to in front of the
// place point, in, lower, trigger (open), rise off the object, menu (home). Under coupled control
// the body follows by itself: looking far to the side turns the base (eq. 3), looking down or
// reaching high moves the torso (eqs. 2, 4), reaching past the workspace region drives the
// base (eq. 5). In the baseline interface the same plan would need touchpad presses, which
// this operator does not make: it is the coupled-control demonstrator (the simulated
// participants of the study toolkit drive both interfaces).
//
// The hand moves its target at most `hand_speed`, turns at most `hand_turn_rate`; a
// waypoint is reached when the measured grasp frame is within `position_tolerance`; a
// phase that takes longer than `phase_timeout` ends the plan as failed.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string_view>

#include "bodyfollow/core/geometry.hpp"
#include "bodyfollow/core/operator_input.hpp"
#include "bodyfollow/core/robot_state.hpp"

namespace bodyfollow::session {

struct ScriptedOperatorConfig {
  core::Side hand = core::Side::right;
  double hand_speed = 0.15;          // m/s
  double fine_speed = 0.06;          // m/s into and out of the grasp and the place
  double hand_turn_rate = 0.8;       // rad/s
  double position_tolerance = 0.02;  // m
  double grasp_height = 0.10;        // m above the object's bottom
  // The object's axis sits between the finger pads this far beyond the grasping frame.
  double pad_reach = 0.05;          // m
  double approach_distance = 0.12;  // m in front of the grasp pose
  double lift_height = 0.04;        // m
  double retreat_distance = 0.16;   // m pulled back before carrying
  double release_lift = 0.12;       // m the open hand rises off the object
  double gripper_wait = 1.0;        // s for the fingers to close or open
  double look_time = 1.0;           // s looking at the object before reaching
  double phase_timeout = 40.0;      // s
  // The workspace region of eqs. 4-5 (controller manipulation_coupling), as the operator
  // knows it from the display's dotted lines: to move the body it holds the hand `push`
  // past a boundary, and brings it back inside once the goal is within reach, so the body
  // stops (a hand left past a boundary keeps the base or torso moving).
  double region_x_min = 0.10, region_x_max = 0.60;
  double region_y_min = -0.50, region_y_max = 0.50;
  double region_z_min = 0.50, region_z_max = 1.00;
  double push = 0.05;  // m
  // A hand that makes no headway for `stall_time` (the arm cannot get there from where the
  // robot stands) is held past the boundary in the direction it must go, so the body moves
  // there instead, until the hand arrives.
  double stall_time = 1.0;        // s
  double stall_progress = 0.005;  // m of headway that counts
};

enum class OperatorPhase : std::uint8_t {
  look = 0,
  activate,
  pre_grasp,
  grasp,
  close,
  lift,
  pull_back,
  carry,
  insert,
  lower,
  open,
  back_off,
  home,
  done,
  failed,
};
inline constexpr std::array<std::string_view, 15> kOperatorPhaseNames{
    "look",   "activate", "pre_grasp", "grasp",    "close", "lift", "pull_back", "carry",
    "insert", "lower",    "open",      "back_off", "home",  "done", "failed"};

// What the operator sees this tick: the robot, where the base stands in the world (odometry
// = world frame in simulation), and the object.
struct OperatorView {
  double t = 0.0;
  core::RobotState robot;
  core::Vec3 p_W_object;  // bottom centre of the object, world
};

class ScriptedOperator {
 public:
  // `p_W_place`: where the object's bottom centre should end up (on the support surface).
  ScriptedOperator(const ScriptedOperatorConfig& config, const core::Vec3& p_W_object_start,
                   const core::Vec3& p_W_place);

  // The operator's devices this tick.
  [[nodiscard]] core::OperatorInput act(const OperatorView& view);

  [[nodiscard]] OperatorPhase phase() const { return phase_; }
  [[nodiscard]] bool finished() const {
    return phase_ == OperatorPhase::done || phase_ == OperatorPhase::failed;
  }
  [[nodiscard]] double phase_started() const { return phase_started_; }

 private:
  void enter(OperatorPhase phase, double t);
  [[nodiscard]] core::Vec3 waypoint_W(OperatorPhase phase) const;
  void move_hand_toward(const core::Vec3& p_B_goal, const core::Quat& R_B_goal, double dt,
                        const core::RobotState& robot);
  void watch_headway(double error, const Eigen::Vector3d& p_B_error, double t);

  ScriptedOperatorConfig config_;
  core::Vec3 p_W_grasp_{};
  core::Vec3 p_W_place_grasp_{};
  core::Vec3 approach_W_{};        // unit, horizontal: from the robot to the object
  core::Vec3 place_approach_W_{};  // unit, horizontal: from the robot to the place point
  OperatorPhase phase_ = OperatorPhase::look;
  double phase_started_ = 0.0;
  double last_t_ = 0.0;
  bool started_ = false;
  int press_ticks_ = 0;  // a button is held for a few ticks, then released
  core::OperatorInput input_;
  // The clutch: controller and end-effector poses when the arm became active.
  core::Pose X_O_C_latched_;
  core::Pose X_B_EE_latched_;
  double torso_latched_ = 0.0;
  core::Pose X_B_target_;  // where the hand is sending the target now
  // Stall detection of the current waypoint.
  double best_error_ = 0.0;
  double best_error_time_ = 0.0;
  int push_axis_ = -1;  // 0 x, 1 y, 2 z: held past the region on this axis; -1 none
  double push_sign_ = 0.0;
};

}  // namespace bodyfollow::session
