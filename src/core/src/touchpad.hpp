#pragma once
// Touchpad press classification (Algorithm 1, lines 13-15; public-baseline thresholds).
#include "bodyfollow/core/operator_input.hpp"
#include "bodyfollow/core/press_events.hpp"
#include "bodyfollow/core/touchpad_config.hpp"

namespace bodyfollow::core {

// Left pad, base translation: one of eight directions. An axis counts when the pad is
// pressed, |axis| > dead_zone and the other axis does not dominate it (exceed it by
// `dominance`); both axes counting is a diagonal.
[[nodiscard]] PadDirection classify_translation_pad(const Touchpad& pad,
                                                    const TouchpadConfig& config) noexcept;

// Right pad, torso (up/down) or base rotation (left/right): the dominant axis only, as the
// public baseline chooses "rotation vs torso when one axis exceeds the other by 0.2".
[[nodiscard]] PadDirection classify_torso_rotation_pad(const Touchpad& pad,
                                                       const TouchpadConfig& config) noexcept;

// Direction components in base_footprint: forward (+1 up, -1 down), left (+1 left, -1 right).
struct PadAxes {
  int forward = 0;
  int left = 0;
};
[[nodiscard]] PadAxes pad_axes(PadDirection direction) noexcept;

[[nodiscard]] inline bool is_vertical(PadDirection d) {
  return d == PadDirection::up || d == PadDirection::down;
}
[[nodiscard]] inline bool is_horizontal(PadDirection d) {
  return d == PadDirection::left || d == PadDirection::right;
}

}  // namespace bodyfollow::core
