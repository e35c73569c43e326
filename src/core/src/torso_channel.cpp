#include "torso_channel.hpp"

#include <algorithm>

#include "coupling_choice.hpp"
#include "touchpad.hpp"

namespace bodyfollow::core {
namespace {

// Moves `target` by `delta` inside the torso range; only motion back toward the range is
// allowed from outside it (the public baseline's guard: below it only upward steps).
// Returns the distance moved; sets at_limit when the move was cut.
double move_within(const TorsoConfig& config, double& target, double delta, bool& at_limit) {
  const double before = target;
  at_limit = false;
  if (delta > 0.0) {
    if (target >= config.max_position) {
      at_limit = true;
    } else if (target + delta > config.max_position) {
      target = config.max_position;
      at_limit = true;
    } else {
      target += delta;
    }
  } else if (delta < 0.0) {
    if (target <= config.min_position) {
      at_limit = true;
    } else if (target + delta < config.min_position) {
      target = config.min_position;
      at_limit = true;
    } else {
      target += delta;
    }
  }
  return target - before;
}

}  // namespace

TorsoCommand torso_channel(const TorsoConfig& config, const TorsoChannelInput& in, double& target,
                           CommandExplanation& why, double& step_applied) noexcept {
  const bool pad_drives = in.mode != ChannelMode::coupled && is_vertical(in.pad);
  const bool coupling_drives =
      in.mode != ChannelMode::baseline && !(in.mode == ChannelMode::both && pad_drives);
  why.touchpad_override = in.mode == ChannelMode::both && pad_drives;

  double velocity = 0.0;
  double step = 0.0;
  if (coupling_drives) {
    const TorsoSum sum = saturated_torso_sum(*in.terms, config.speed);
    velocity = sum.value;
    why.rule = sum.rule;
    why.cause = sum.cause;
    why.saturated = sum.saturated;
  } else if (pad_drives) {
    // The step fires on the press edge; holding the pad afterwards keeps the channel.
    step = in.pad_edge ? (in.pad == PadDirection::up ? config.step : -config.step) : 0.0;
    why.rule = Rule::touchpad;
    why.cause = {Rule::touchpad, Side::right, Boundary::none, in.pad_y, 0.0, step};
  }

  const double motion = step != 0.0 ? step : velocity;
  if ((motion > 0.0 && in.blocked->torso_up) || (motion < 0.0 && in.blocked->torso_down)) {
    why.blocked = true;
    step = 0.0;
    velocity = 0.0;
  }
  bool at_limit = false;
  if (step != 0.0) {
    step_applied = move_within(config, target, step, at_limit);
  } else if ((velocity > 0.0 && target >= config.max_position) ||
             (velocity < 0.0 && target <= config.min_position)) {
    velocity = 0.0;  // at the end of the range: no rate toward it
    at_limit = true;
  } else if (velocity != 0.0) {
    // A last stretch cut at the range's end keeps its rate this tick (reported).
    static_cast<void>(move_within(config, target, velocity * in.dt, at_limit));
  }
  why.at_limit = at_limit;
  why.value = velocity;
  return {velocity, target};
}

}  // namespace bodyfollow::core
