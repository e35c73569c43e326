#pragma once
// The controller: the baseline hybrid interface (Algorithm 1) and coupled egocentric control
// (eqs. 1-7, Table I) as one pure step. docs/controller.md describes it rule by rule.
//
// Shape: a Controller owns a validated, const configuration and a ControllerState value.
// step() reads operator input, robot state, perception and the time, and returns commands,
// press events, a status and the explanation record. It allocates nothing, throws nothing,
// reads no clock and does no I/O; the same inputs from the same state give the same result.
// The class exists so a step can never run on an unvalidated configuration; the state is a
// plain value (state(), restore()) so tests and replays can snapshot and compare it.
#include "bodyfollow/core/commands.hpp"
#include "bodyfollow/core/controller_config.hpp"
#include "bodyfollow/core/controller_state.hpp"
#include "bodyfollow/core/explanation.hpp"
#include "bodyfollow/core/operator_input.hpp"
#include "bodyfollow/core/perception.hpp"
#include "bodyfollow/core/press_events.hpp"
#include "bodyfollow/core/robot_state.hpp"
#include "bodyfollow/core/step_status.hpp"

namespace bodyfollow::core {

struct StepResult {
  StepStatus status = StepStatus::ok;
  InputFault fault;  // what was rejected (field none when ok)
  Commands commands;
  PressEvents presses;  // press edges seen this tick (none when rejected)
  Explanation explanation;
};

class Controller {
 public:
  // Throws std::invalid_argument listing every configuration problem (config::validate).
  explicit Controller(const ControllerConfig& config);

  // One control tick at time t (s, any origin, non-decreasing). Rejected inputs (NaN, Inf,
  // non-unit quaternion, out of range, time going back) leave the state untouched and return
  // a safe hold: zero velocities, every target as last sent.
  [[nodiscard]] StepResult step(const OperatorInput& input, const RobotState& robot,
                                const Perception& perception, double t) noexcept;

  // Switches channel modes at run time (Phase II); takes effect on the next step. The modes
  // in force are recorded in every explanation, so a log replays with them.
  void set_modes(const ChannelModes& modes) noexcept { state_.modes = modes; }

  [[nodiscard]] const ControllerConfig& config() const noexcept { return config_; }
  [[nodiscard]] const ControllerState& state() const noexcept { return state_; }
  void restore(const ControllerState& state) noexcept { state_ = state; }
  // Back to the state of a new controller (arms paused, nothing latched).
  void reset() noexcept;

 private:
  StepResult hold(StepStatus status, const InputFault& fault) const noexcept;

  ControllerConfig config_;
  ControllerState state_;
};

}  // namespace bodyfollow::core
