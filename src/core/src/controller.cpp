#include "bodyfollow/core/controller.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "arm_clutch.hpp"
#include "base_channel.hpp"
#include "head_mapping.hpp"
#include "input_check.hpp"
#include "manipulation_coupling.hpp"
#include "perception_coupling.hpp"
#include "torso_channel.hpp"
#include "touchpad.hpp"

namespace bodyfollow::core {
namespace {

const ControllerConfig& validated(const ControllerConfig& config) {
  const std::vector<config::Problem> problems = config::validate(config);
  if (problems.empty()) return config;
  std::ostringstream message;
  message << "invalid controller configuration (" << problems.size() << " problem"
          << (problems.size() == 1 ? "" : "s") << "):";
  for (const config::Problem& p : problems) message << "\n  " << p.path << ": " << p.message;
  throw std::invalid_argument(message.str());
}

PadDirection classify(Side side, const Touchpad& pad, const TouchpadConfig& config) {
  return side == Side::left ? classify_translation_pad(pad, config)
                            : classify_torso_rotation_pad(pad, config);
}

// Takes the first accepted tick's robot state as the targets to hold, and its button and
// touchpad levels as the reference for edges (so nothing held at start counts as a press).
void initialize(const ControllerConfig& config, const OperatorInput& input, const RobotState& robot,
                double t, ControllerState& state) {
  state.initialized = true;
  state.t_previous = t;
  state.head = clamp_head(config.head, robot.head_pan, robot.head_tilt);
  state.torso_target = robot.torso;
  for (const Side side : kSides) {
    const std::size_t i = index(side);
    ArmClutchState& arm = state.arms[i];
    arm.X_B_EE_target = normalized(robot.arms[i].X_B_EE);
    arm.grip = input.hands[i].grip;
    arm.menu = input.hands[i].menu;
    arm.trigger = input.hands[i].trigger;
    state.touchpad[i] = classify(side, input.hands[i].touchpad, config.touchpad);
  }
}

// Press edges of this tick and the classified touchpads; every edge is an event (study
// metrics), whatever it then does.
struct Presses {
  std::array<ButtonEdges, kSideCount> edges{};
  std::array<PadDirection, kSideCount> pads{};
  std::array<bool, kSideCount> pad_edge{};  // the pad's direction changed to a new one
};

Presses detect_presses(const ControllerConfig& config, const OperatorInput& input,
                       const ControllerState& s, PressEvents& events) {
  Presses p;
  for (const Side side : kSides) {
    const std::size_t i = index(side);
    const HandController& hand = input.hands[i];
    const ArmClutchState& arm = s.arms[i];
    p.edges[i] = {hand.grip && !arm.grip, hand.menu && !arm.menu, hand.trigger && !arm.trigger};
    p.pads[i] = classify(side, hand.touchpad, config.touchpad);
    p.pad_edge[i] = p.pads[i] != PadDirection::none && p.pads[i] != s.touchpad[i];
    if (p.edges[i].grip) events.push({side, Button::grip, PadDirection::none});
    if (p.edges[i].menu) events.push({side, Button::menu, PadDirection::none});
    if (p.edges[i].trigger) events.push({side, Button::trigger, PadDirection::none});
    if (p.pad_edge[i]) events.push({side, Button::touchpad, p.pads[i]});
  }
  return p;
}

// The coupling terms (eqs. 2-5) of the channels not in baseline mode, into the explanation.
// An untracked headset or an arm outside A drives nothing, and its hysteresis memory resets.
void evaluate_coupling(const ControllerConfig& config, const OperatorInput& input,
                       const RobotState& robot, const Perception& perception, const Commands& out,
                       ControllerState& s, Explanation& why) {
  const ChannelModes& modes = s.modes;
  const bool torso_couples = modes.torso != ChannelMode::baseline;
  const bool head_tracked = input.headset.tracked;
  if (torso_couples && head_tracked) {
    why.torso_terms.head = head_tilt_term(config.perception_coupling, config.head, out.head.tilt,
                                          config.torso.speed, s.tilt);
  } else {
    s.tilt = {};
  }
  if (modes.base_rotation != ChannelMode::baseline && head_tracked) {
    why.rotation_term = head_pan_term(config.perception_coupling, config.head, out.head.pan,
                                      config.base.rotation_speed(perception.base_mode), s.pan);
  } else {
    s.pan = {};
  }
  const bool translation_couples = modes.base_forward_backward != ChannelMode::baseline ||
                                   modes.base_sideways != ChannelMode::baseline;
  const ManipulationCouplingConfig& region = config.manipulation_coupling;
  const double speed = config.base.translation_speed(perception.base_mode);
  for (const Side side : kSides) {
    const std::size_t i = index(side);
    ArmClutchState& arm = s.arms[i];
    ArmExplanation& arm_why = why.arms[i];
    if (!arm_why.in_active_set) {
      arm.x = arm.y = arm.z = {};
      continue;
    }
    const Vec3& p =
        region.signal == ArmSignal::measured ? robot.arms[i].X_B_EE.p : out.arms[i].X_B_EE_target.p;
    arm_why.p_signal = p;
    if (torso_couples) {
      why.torso_terms.arms[i] = arm_height_term(region, side, p.z, config.torso.speed, arm.z);
    } else {
      arm.z = {};
    }
    if (translation_couples) {
      why.reach.arms[i] = arm_reach_terms(region, side, p.x, p.y, speed, arm.x, arm.y);
    } else {
      arm.x = arm.y = {};
    }
  }
  const TorsoTerms& terms = why.torso_terms;
  why.torso_terms.sum = terms.head.value + terms.arms[0].value + terms.arms[1].value;
}

}  // namespace

Controller::Controller(const ControllerConfig& config) : config_(validated(config)) {
  reset();
}

void Controller::reset() noexcept {
  state_ = ControllerState{};
  state_.modes = config_.modes;
}

StepResult Controller::hold(StepStatus status, const InputFault& fault) const noexcept {
  StepResult r;
  r.status = status;
  r.fault = fault;
  Commands& c = r.commands;
  c.targets_valid = state_.initialized;
  c.head = state_.head;
  c.torso.position = state_.torso_target;
  Explanation& why = r.explanation;
  why.modes = state_.modes;
  why.head.rule = Rule::safe_hold;
  why.torso.rule = Rule::safe_hold;
  why.base_vx.rule = Rule::safe_hold;
  why.base_vy.rule = Rule::safe_hold;
  why.base_wz.rule = Rule::safe_hold;
  for (const Side side : kSides) {
    const ArmClutchState& arm = state_.arms[index(side)];
    c.arms[index(side)] = {arm.mode, arm.X_B_EE_target, config_.arms.home, arm.gripper};
    why.arms[index(side)].rule = Rule::safe_hold;
  }
  return r;
}

StepResult Controller::step(const OperatorInput& input, const RobotState& robot,
                            const Perception& perception, double t) noexcept {
  const InputVerdict verdict =
      check_inputs(config_.input, input, robot, t, state_.initialized, state_.t_previous);
  if (verdict.status != StepStatus::ok) return hold(verdict.status, verdict.fault);

  StepResult r;
  Commands& out = r.commands;
  Explanation& why = r.explanation;
  ControllerState& s = state_;
  if (!s.initialized) initialize(config_, input, robot, t, s);
  const double gap = t - s.t_previous;
  why.dt = std::min(gap, config_.input.max_time_step);
  why.dt_clamped = gap > config_.input.max_time_step;
  why.modes = s.modes;
  out.targets_valid = true;

  const Presses presses = detect_presses(config_, input, s, r.presses);
  const std::size_t L = index(Side::left);
  const std::size_t R = index(Side::right);

  // Head (Algorithm 1, line 5).
  out.head = map_head(config_.head, input.headset, why.dt, s.head, why.head);
  s.head = out.head;

  // Arms (Algorithm 1, lines 6-12) and the active set A of eqs. 6-7.
  for (const Side side : kSides) {
    const std::size_t i = index(side);
    update_arm(config_.arms, input.hands[i], presses.edges[i], robot.arms[i], robot.torso, t,
               s.arms[i], out.arms[i], why.arms[i]);
  }

  evaluate_coupling(config_, input, robot, perception, out, s, why);

  // Torso (Algorithm 1, line 13 / eq. 6).
  const TorsoChannelInput torso_in{.mode = s.modes.torso,
                                   .pad = presses.pads[R],
                                   .pad_edge = presses.pad_edge[R],
                                   .pad_y = input.hands[R].touchpad.y,
                                   .terms = &why.torso_terms,
                                   .dt = why.dt,
                                   .blocked = &perception.blocked};
  out.torso =
      torso_channel(config_.torso, torso_in, s.torso_target, why.torso, why.torso_terms.step);

  // Base (Algorithm 1, lines 14-15 / eqs. 3, 7).
  const BaseChannelInput base_in{.modes = s.modes,
                                 .translation_pad = presses.pads[L],
                                 .rotation_pad = presses.pads[R],
                                 .left_pad_x = input.hands[L].touchpad.x,
                                 .left_pad_y = input.hands[L].touchpad.y,
                                 .right_pad_x = input.hands[R].touchpad.x,
                                 .rotation_term = &why.rotation_term,
                                 .reach = &why.reach,
                                 .perception = &perception};
  BaseExplanations base_why;
  out.base = base_channel(config_.base, base_in, base_why);
  why.base_vx = base_why.vx;
  why.base_vy = base_why.vy;
  why.base_wz = base_why.wz;
  why.reach.active = base_why.candidates;

  // The reference for next tick's edges.
  for (const Side side : kSides) {
    const std::size_t i = index(side);
    s.arms[i].grip = input.hands[i].grip;
    s.arms[i].menu = input.hands[i].menu;
    s.arms[i].trigger = input.hands[i].trigger;
    s.touchpad[i] = presses.pads[i];
  }
  s.t_previous = t;
  return r;
}

}  // namespace bodyfollow::core
