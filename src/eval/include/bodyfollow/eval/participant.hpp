#pragma once
// The simulated participant of a trial: it does the scene's task plan (every object in
// turn: look for it, move the body to it, reach, grasp, lift, move the body to the target,
// place, return the arm) through the same OperatorInput a person's headset and controllers
// give, from what a person sees each tick (the robot, the objects, the safety layer's alerts
// of the last tick). The plan is the same in every interface; how the body gets moved
// differs, per channel: touchpad presses (baseline) or looking and reaching past the
// workspace region (coupled). The human motion (reaction times, min-jerk reaches with Fitts
// durations and corrective sub-movements, re-clutching, head turns, presses, tremor) comes
// from the human model (human_*.hpp, docs/participants.md).
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "bodyfollow/core/channel_modes.hpp"
#include "bodyfollow/core/controller_config.hpp"
#include "bodyfollow/core/operator_input.hpp"
#include "bodyfollow/core/robot_state.hpp"
#include "bodyfollow/core/safety_report.hpp"
#include "bodyfollow/eval/participant_profile.hpp"
#include "bodyfollow/eval/task_plan.hpp"

namespace bodyfollow::eval {

class ParticipantBody;

// What the participant sees this tick.
struct ParticipantView {
  double t = 0.0;
  core::RobotState robot;
  std::span<const sim::Vec3> object_centres;  // task monitor, indexed as the scene's objects
  std::span<const sim::Vec3> object_axes;     // each object's own axis, W (empty: upright)
  // Per object, its cloth particles, W (empty: a rigid object, or not seen): the cloth's edge.
  std::span<const std::span<const sim::Vec3>> object_points;
  std::span<const std::uint8_t> placed;        // per scene object: 1 once placed
  const core::SafetyReport* safety = nullptr;  // the last tick's (nullptr before the first)
  // Each arm's mode as the display shows it after the last tick (paused, active, homing).
  std::array<core::ArmMode, 2> arm_modes{};
};

struct ParticipantAction {
  core::OperatorInput input;
  core::ChannelModes modes;  // what the participant wants each channel in (Phase II choice)
};

class SimulatedParticipant {
 public:
  // `interface`: baseline | coupled | choice. `period`: the control tick (s). Throws
  // std::runtime_error for another interface.
  SimulatedParticipant(std::vector<ObjectTask> plan, const std::string& interface,
                       const ParticipantProfile& profile, const core::ControllerConfig& controller,
                       double period, std::uint64_t seed);
  ~SimulatedParticipant();
  SimulatedParticipant(const SimulatedParticipant&) = delete;
  SimulatedParticipant& operator=(const SimulatedParticipant&) = delete;

  // The scene's furniture footprints: where the base can stand and turn.
  void set_furniture(std::vector<Footprint> furniture);
  // Where each arm's grasp frame goes when sent home (B, with the torso at 0; it rises with
  // the torso), indexed by core::index(side): a person who has seen the arm go home knows
  // where it will be.
  void set_home_hands(const std::array<core::Vec3, 2>& p_B_at_torso_0);

  [[nodiscard]] const ParticipantAction& act(const ParticipantView& view);

  // Every object handled (or the participant gave up).
  [[nodiscard]] bool finished() const;
  // "" while working or when done; "gave_up:<object> <activity>" when it gave up.
  [[nodiscard]] const std::string& failure() const;
  // Index into the plan of the object being handled (plan size when finished).
  [[nodiscard]] std::size_t current() const;
  [[nodiscard]] const std::vector<ObjectTask>& plan() const;
  // What the participant is doing now ("pre_grasp", "carry", ...), for traces and stills.
  [[nodiscard]] std::string_view activity() const;
  // The body motion in progress (ParticipantBody::motion), for traces.
  [[nodiscard]] std::string_view body_motion() const;
  // The body's drive (stand, detour, heading), for traces.
  [[nodiscard]] const ParticipantBody& body() const;
  // The hand operating the current object.
  [[nodiscard]] core::Side hand() const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace bodyfollow::eval
