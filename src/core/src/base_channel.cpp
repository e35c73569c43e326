#include "base_channel.hpp"

#include <cmath>

#include "coupling_choice.hpp"
#include "touchpad.hpp"

namespace bodyfollow::core {
namespace {

bool coupling_drives(ChannelMode mode, bool pad_engaged) {
  return mode != ChannelMode::baseline && !(mode == ChannelMode::both && pad_engaged);
}

// Zeroes a component moving toward a blocked direction and reports it.
void apply_block(double& value, bool block_positive, bool block_negative, CommandExplanation& why) {
  if ((value > 0.0 && block_positive) || (value < 0.0 && block_negative)) {
    value = 0.0;
    why.blocked = true;
  }
  why.value = value;
}

}  // namespace

BaseTwist base_channel(const BaseConfig& config, const BaseChannelInput& in,
                       BaseExplanations& why) noexcept {
  const BaseSpeedMode speed_mode = in.perception->base_mode;
  const double v = config.translation_speed(speed_mode);
  const double w = config.rotation_speed(speed_mode);
  BaseTwist twist;

  // Rotation: right pad left/right, or eq. 3.
  const bool rotate_pad =
      in.modes.base_rotation != ChannelMode::coupled && is_horizontal(in.rotation_pad);
  if (rotate_pad) {
    twist.wz = in.rotation_pad == PadDirection::left ? w : -w;
    why.wz.rule = Rule::touchpad;
    why.wz.cause = {Rule::touchpad, Side::right, Boundary::none, in.right_pad_x, 0.0, twist.wz};
    why.wz.touchpad_override = in.modes.base_rotation == ChannelMode::both;
  } else if (coupling_drives(in.modes.base_rotation, false)) {
    twist.wz = in.rotation_term->value;
    why.wz.rule = twist.wz != 0.0 ? Rule::eq3_head_pan : Rule::none;
    why.wz.cause = *in.rotation_term;
  }

  // Translation: left pad (eight directions, the mode's speed in every one), or eqs. 5, 7.
  const bool pad_engaged = in.translation_pad != PadDirection::none;
  const bool fb_pad = in.modes.base_forward_backward != ChannelMode::coupled && pad_engaged;
  const bool side_pad = in.modes.base_sideways != ChannelMode::coupled && pad_engaged;
  const TranslationChoice choice =
      choose_translation(*in.reach, coupling_drives(in.modes.base_forward_backward, pad_engaged),
                         coupling_drives(in.modes.base_sideways, pad_engaged));
  why.candidates = choice.candidates;
  const PadAxes axes = pad_axes(in.translation_pad);
  const double per_axis = axes.forward != 0 && axes.left != 0 ? v / std::sqrt(2.0) : v;
  if (fb_pad) {
    twist.vx = axes.forward * per_axis;
    why.vx.rule = Rule::touchpad;
    why.vx.cause = {Rule::touchpad, Side::left, Boundary::none, in.left_pad_y, 0.0, twist.vx};
    why.vx.touchpad_override = in.modes.base_forward_backward == ChannelMode::both;
  } else if (choice.rule != Rule::none) {
    twist.vx = choice.vx;
    why.vx.rule = choice.rule;
    why.vx.cause = choice.cause;
  }
  if (side_pad) {
    twist.vy = axes.left * per_axis;
    why.vy.rule = Rule::touchpad;
    why.vy.cause = {Rule::touchpad, Side::left, Boundary::none, in.left_pad_x, 0.0, twist.vy};
    why.vy.touchpad_override = in.modes.base_sideways == ChannelMode::both;
  } else if (choice.rule != Rule::none) {
    twist.vy = choice.vy;
    why.vy.rule = choice.rule;
    why.vy.cause = choice.cause;
  }

  const MotionBlocks& b = in.perception->blocked;
  apply_block(twist.vx, b.forward, b.backward, why.vx);
  apply_block(twist.vy, b.left, b.right, why.vy);
  apply_block(twist.wz, b.turn_left, b.turn_right, why.wz);
  return twist;
}

}  // namespace bodyfollow::core
