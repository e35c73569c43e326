#pragma once
// How the simulated participant moves the robot's body and where they look. The task plan
// asks for a standing pose (x, y, yaw in W); the participant turns and drives there one
// motion at a time, re-judging from what they see after each, and each channel moves the way
// its mode says: touchpad presses held for the time the person estimates (baseline: right pad
// left/right turns, left pad drives; plan_pad_press), or looking past the eq. 3 threshold
// (rotation) and holding the hand past the workspace region (eq. 5, translation) in coupled
// control. Outside an intended turn a coupled-control participant keeps their gaze inside
// the thresholds (what training teaches: looking far turns the robot).
#include <limits>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "bodyfollow/core/channel_modes.hpp"
#include "bodyfollow/core/controller_config.hpp"
#include "bodyfollow/core/operator_input.hpp"
#include "bodyfollow/core/robot_state.hpp"
#include "bodyfollow/core/safety_report.hpp"
#include "bodyfollow/eval/base_stall.hpp"
#include "bodyfollow/eval/human_head_turn.hpp"
#include "bodyfollow/eval/human_touchpad.hpp"
#include "bodyfollow/eval/human_tremor.hpp"
#include "bodyfollow/eval/participant_hand.hpp"
#include "bodyfollow/eval/task_plan.hpp"
#include "bodyfollow/eval/torso_progress.hpp"

namespace bodyfollow::eval {

class ParticipantBody {
 public:
  ParticipantBody(const ParticipantProfile& profile, const core::ControllerConfig& controller,
                  HumanRandom& rng);
  void set_furniture(std::vector<Footprint> furniture) { furniture_ = std::move(furniture); }

  // Each tick before deciding: what the person sees, and the channel modes in force.
  void begin_tick(double t, const core::RobotState& robot, const core::SafetyReport* safety,
                  const core::ChannelModes& modes, ParticipantHand& hand);

  // No height a held object must keep while the body moves.
  static constexpr double kNoCarryHeight = -std::numeric_limits<double>::infinity();
  // Whether the operating hand holds an object (the body avoids backing up with it), and how
  // high (B) it is to stay while the body moves (over a container's rim).
  void set_carrying(bool carrying, double keep_above = kNoCarryHeight) {
    carrying_ = carrying;
    keep_above_ = keep_above;
  }

  // Move the body to `pose` (x, y, yaw in W).
  void start(const std::array<double, 3>& pose, double t);
  [[nodiscard]] bool busy() const { return goal_.has_value() || torso_goal_ >= 0.0; }
  // Raise or lower the torso so that a hand at height `z_B` (B, now) is in the comfortable
  // band (nothing when it already is).
  void raise_for(double z_B);
  // The comfortable band of grasp-frame heights (B) with the torso at `torso`.
  [[nodiscard]] static double hand_low(double torso);
  [[nodiscard]] static double hand_high(double torso);
  // An end-effector goal (B) out of the arm's reach: move the body by what lies beyond a
  // comfortable reach (the torso for height, the base for x/y).
  void nudge_toward(const core::Vec3& goal_B, const core::RobotState& robot, double t);

  // The free standing pose nearest to the robot for reaching `p` on `area`.
  [[nodiscard]] std::array<double, 3> best_stand(const Footprint& area, const core::Vec3& p,
                                                 double reach, double lateral) const;
  // The same for the object's target; also which edge it is approached across.
  [[nodiscard]] std::pair<std::array<double, 3>, int> best_place_stand(const ObjectTask& task,
                                                                       double reach,
                                                                       double lateral) const;

  // Gaze at a world point (kept inside the coupling thresholds unless turning on purpose).
  void look_at(const core::Vec3& p_W, double t, const core::RobotState& robot);
  [[nodiscard]] bool head_settled(double t) const { return t >= head_.end_time(); }

  // The body motion in progress ("none", "pad_turn", "push", ...), for traces.
  [[nodiscard]] std::string_view motion() const;
  // The standing pose driven to, the detour taken on the way and the heading faced while
  // driving (all W), for traces.
  [[nodiscard]] const std::optional<std::array<double, 3>>& stand() const { return goal_; }
  [[nodiscard]] const std::optional<std::array<double, 3>>& detour() const { return detour_; }
  [[nodiscard]] const std::optional<double>& heading() const { return heading_; }

  // Headset and both touchpads this tick.
  void write(double t, core::OperatorInput& input, HeadNoise& noise);

 private:
  enum class Motion { none, pad_turn, pad_drive, pad_torso, gaze_turn, gaze_tilt, lift_push, push };
  void set_torso_goal(double torso);
  void end_torso_motion(double t);
  // s the torso keeps rising after a lift push is let go: until the hand is back inside.
  [[nodiscard]] double lift_coast_s(const core::RobotState& robot,
                                    const ParticipantHand& hand) const;
  // What the display shows this tick: the base's speed mode, the operating arm's alerts, and
  // whether the drive or turn in progress is refused (since when).
  void see_safety(double t, const core::SafetyReport& safety, const ParticipantHand& hand);
  // After a drive the safety layer refused for a reaction time: end it and move the hand
  // clear of the furniture it is beside before the next drive.
  [[nodiscard]] bool drive_refused(double t) const;
  // A push or drive is over: the hand goes to `back_to` (after a reaction time) and the next
  // judgement comes 0.5 s later.
  void end_push(double t, const core::RobotState& robot, ParticipantHand& hand,
                const core::Pose& back_to);
  // A drive or turn was refused: count it in `refusals` and end the motion; the next
  // judgement comes 0.5 s later.
  void count_refusal(double t, int& refusals);
  void clear_hand_of_furniture(double t, const core::RobotState& robot, ParticipantHand& hand);
  // A turn the safety layer refused: step to a roomier spot nearby and turn there, or, after
  // kMaxRefusals refusals or with nowhere roomier, stand here.
  void step_into_room(double t, const core::RobotState& robot, const std::array<double, 3>& goal);
  // Give up this body move where the robot is; the task plan reaches from here or moves the
  // body again.
  void stand_here();
  // Whether the base is still coming nearer its stand (false: it has travelled
  // kFruitlessTravel since it last did); reset_headway() at a new stand.
  [[nodiscard]] bool making_headway(const core::BaseOdometry& base);
  void reset_headway();
  // m from (x, y) to the nearest furniture footprint.
  [[nodiscard]] double clearance(double x, double y) const;
  [[nodiscard]] bool rotation_free(double x, double y) const;
  [[nodiscard]] std::optional<std::array<double, 3>> open_spot(
      const core::BaseOdometry& base, const std::array<double, 3>& goal) const;

  ParticipantProfile profile_;
  ParticipantProfile gaze_profile_;  // the neck range a deliberate turn uses
  core::ControllerConfig controller_;
  HumanRandom& rng_;
  std::vector<Footprint> furniture_;
  core::ChannelModes modes_;
  bool slow_ = true;
  bool carrying_ = false;
  double keep_above_ = kNoCarryHeight;
  bool elbow_alert_ = false;  // the operating arm's elbow or wrist alert of the last tick
  int blocked_pushes_ = 0;    // pushes ended by an elbow alert (this body move)
  // The safety layer refuses the base direction being driven (a hand beside furniture; the
  // display shows the wrist red and the robot does not move): since when (< 0: not now), and
  // how often this body move: drives (a refused forward push also raises the hand) and turns
  // are counted apart, each up to kMaxRefusals.
  double refused_since_ = -1.0;
  // A drive the base does not follow though the safety layer lets it through (held by
  // something it does not watch, such as the arm against a shelf): refused like the others.
  // Windows of 2 cm of let-through motion; under a quarter of it moved is a stall (our choices:
  // a damped drive near furniture still moves as let through, a held one hardly at all).
  BaseStall stall_{0.02, 0.25};
  int refused_drives_ = 0;
  int refused_turns_ = 0;
  // B: how far out the hand rests after a refusal (+inf: no refusal moved it yet)
  double refused_rest_x_ = std::numeric_limits<double>::infinity();
  core::RobotState robot_;
  std::optional<std::array<double, 3>> goal_;
  std::optional<std::array<double, 3>> detour_;  // backing away to turn in the open
  bool drive_first_ = false;  // a turn refused here: drive to the stand as turned, turn there
  bool turn_here_ = false;    // the way faced, now turning to the stand's heading where it stands
  std::optional<double> heading_;  // facing the way to a far goal (W yaw) while driving there
  double torso_goal_ = -1.0;       // baseline torso presses pending (< 0: none)
  int still_presses_ = 0;          // torso presses since it was last seen to move ...
  double press_from_ = 0.0;        // ... from this height (m)
  Motion motion_ = Motion::none;
  int push_axis_ = 0;
  double push_sign_ = 0.0;
  double turn_sign_ = 0.0;
  double tilt_sign_ = 0.0;
  double closest_ = 0.0;    // the base's nearest approach to its stand (this body move)
  double travelled_ = 0.0;  // m the base travelled since it last came kHeadway nearer
  std::optional<core::BaseOdometry> last_odometry_;
  TorsoProgress lift_progress_;  // the torso seen to rise under a lift push
  TorsoProgress tilt_progress_;  // ... and to sink under a gaze tilt
  double ready_at_ = 0.0;
  PadPress left_pad_{}, right_pad_{};
  HeadTurn head_{};
  HeadAngles gaze_goal_{};
  core::Pose rest_B_;  // the hand inside the region to come back to after a push
};

}  // namespace bodyfollow::eval
