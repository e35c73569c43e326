#pragma once
// The simulated participant's operating hand: where they hold the controller and which of its
// buttons they press. Reaches are the human model's (plan_pose_reach: min-jerk sub-movements
// with Fitts durations); a reach needing more travel from the clutch point than the person's
// arm comfortably gives starts with a re-clutch (plan_reclutch). The hand aims at an
// end-effector pose in base_footprint by inverting the clutch as the person sees it on the
// display: target = EE at the latch + controller displacement since the latch, riding with
// the torso (docs/controller.md, "Arms: clutch").
#include <optional>

#include "bodyfollow/core/operator_input.hpp"
#include "bodyfollow/core/robot_state.hpp"
#include "bodyfollow/eval/human_reach.hpp"
#include "bodyfollow/eval/human_reclutch.hpp"

namespace bodyfollow::eval {

class ParticipantHand {
 public:
  // m/s: the mean speed at which the robot's arm follows the hand (the scripted operator's
  // hand_speed, which the tracking IK follows without lag). An assumption, not a published
  // figure: a teleoperator watching the robot moves no faster than it follows, so a reach whose
  // Fitts duration is shorter is slowed to this pace (the same min-jerk path, a slower clock).
  static constexpr double kRobotPace = 0.15;

  ParticipantHand(const ParticipantProfile& profile, HumanRandom& rng);

  void set_side(core::Side side) { side_ = side; }
  [[nodiscard]] core::Side side() const { return side_; }
  // Whether the person expects the arm to follow the controller (after their grip presses).
  [[nodiscard]] bool active() const { return active_; }
  [[nodiscard]] bool pressing(double t) const { return t < press_end_; }

  // Reach so that the end effector goes to `goal_B`, starting at t (re-clutching first when
  // needed), no faster on average than `pace` (m/s), keeping to `corridor` (B) if it has one.
  void reach(const core::Pose& goal_B, double t, const core::RobotState& robot,
             double pace = kRobotPace, const Corridor& corridor = {});
  // The reach in progress is over (the hand at rest where it aimed).
  [[nodiscard]] bool reached(double t) const;
  // The reach (and any re-clutch and press) is over and the arm had time to follow.
  [[nodiscard]] bool settled(double t) const;

  // Stop the reach in progress: the controller stays where it is now.
  void hold() { reach_.reset(); }

  void press_grip(double t);
  void press_trigger(double t);
  void press_menu(double t);

  // The controller this tick: intended pose + tremor/tracking `noise`, buttons. Latches the
  // clutch as the controller does on a grip press edge.
  void write(double t, const core::RobotState& robot, const core::Vec3& noise,
             core::HandController& out);

 private:
  enum class Button { none, grip, trigger, menu };
  void press(Button button, double t);
  void plan(const core::Pose& goal_C, double t, double pace, const Corridor& corridor);
  [[nodiscard]] core::Pose controller_for(const core::Pose& goal_B,
                                          const core::RobotState& robot) const;

  ParticipantProfile profile_;
  HumanRandom& rng_;
  core::Side side_ = core::Side::right;
  bool active_ = false;
  core::Pose pose_{{0.3, 0.0, 1.0}, {}};  // intended controller pose in O
  std::optional<PoseReachPlan> reach_;
  double reach_stretch_ = 1.0;  // the plan's clock runs this much slower (the robot's pace)
  std::optional<ReclutchPlan> reclutch_;
  bool reclutch_grip_was_ = false;
  // The reach after the re-clutch.
  struct PendingReach {
    core::Pose goal_B;
    double pace;
    Corridor corridor;
  };
  std::optional<PendingReach> pending_;
  Button button_ = Button::none;
  double press_start_ = 0.0, press_end_ = 0.0;
  bool grip_was_ = false;
  // The clutch as the controller latched it.
  core::Pose latch_C_, latch_EE_;
  double latch_torso_ = 0.0;
};

}  // namespace bodyfollow::eval
