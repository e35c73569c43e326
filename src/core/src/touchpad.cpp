#include "touchpad.hpp"

#include <cmath>

namespace bodyfollow::core {
namespace {

PadDirection from_signs(int up, int right) {
  if (up > 0)
    return right > 0 ? PadDirection::up_right
                     : (right < 0 ? PadDirection::up_left : PadDirection::up);
  if (up < 0)
    return right > 0 ? PadDirection::down_right
                     : (right < 0 ? PadDirection::down_left : PadDirection::down);
  return right > 0 ? PadDirection::right : (right < 0 ? PadDirection::left : PadDirection::none);
}

int sign(double v) {
  return v > 0.0 ? 1 : -1;
}

}  // namespace

PadDirection classify_translation_pad(const Touchpad& pad, const TouchpadConfig& config) noexcept {
  if (!pad.pressed) return PadDirection::none;
  const double ax = std::abs(pad.x);
  const double ay = std::abs(pad.y);
  const bool x_counts = ax > config.dead_zone && !(ay > ax + config.dominance);
  const bool y_counts = ay > config.dead_zone && !(ax > ay + config.dominance);
  return from_signs(y_counts ? sign(pad.y) : 0, x_counts ? sign(pad.x) : 0);
}

PadDirection classify_torso_rotation_pad(const Touchpad& pad,
                                         const TouchpadConfig& config) noexcept {
  if (!pad.pressed) return PadDirection::none;
  const double ax = std::abs(pad.x);
  const double ay = std::abs(pad.y);
  if (ay > config.dead_zone && ay > ax + config.dominance) return from_signs(sign(pad.y), 0);
  if (ax > config.dead_zone && ax > ay + config.dominance) return from_signs(0, sign(pad.x));
  return PadDirection::none;
}

PadAxes pad_axes(PadDirection direction) noexcept {
  switch (direction) {
    case PadDirection::none:
      return {0, 0};
    case PadDirection::up:
      return {1, 0};
    case PadDirection::down:
      return {-1, 0};
    case PadDirection::left:
      return {0, 1};
    case PadDirection::right:
      return {0, -1};
    case PadDirection::up_left:
      return {1, 1};
    case PadDirection::up_right:
      return {1, -1};
    case PadDirection::down_left:
      return {-1, 1};
    case PadDirection::down_right:
      return {-1, -1};
  }
  return {0, 0};
}

}  // namespace bodyfollow::core
