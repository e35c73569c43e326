#include "bodyfollow/gui/desktop_input.hpp"

#include <algorithm>
#include <cmath>

namespace bodyfollow::gui {
namespace {

// R = Rz(yaw) * Ry(-pitch): yaw turns left about +z; positive pitch looks up (a rotation
// about +y by a positive angle would tilt the x axis down).
core::Quat yaw_pitch(double yaw, double pitch) {
  const double cy = std::cos(0.5 * yaw), sy = std::sin(0.5 * yaw);
  const double cp = std::cos(-0.5 * pitch), sp = std::sin(-0.5 * pitch);
  // (cy + sy k)(cp + sp j) = cy cp + cy sp j + sy cp k + sy sp (k j = -i)
  return {cy * cp, -sy * sp, cy * sp, sy * cp};
}

double axis(bool positive, bool negative) {
  return (positive ? 1.0 : 0.0) - (negative ? 1.0 : 0.0);
}

}  // namespace

DesktopInput::DesktopInput(const DesktopInputConfig& config)
    : config_(config), hands_(config.hand_start) {}

core::OperatorInput DesktopInput::step(const DesktopKeys& keys, double dt) {
  yaw_ += keys.look_yaw;
  pitch_ = std::clamp(pitch_ + keys.look_pitch, -config_.pitch_limit, config_.pitch_limit);

  core::Vec3& p = hands_[core::index(keys.hand)];
  const double step = config_.hand_speed * std::max(0.0, dt);
  p.x += step * axis(keys.forward, keys.back);
  p.y += step * axis(keys.left, keys.right);
  p.z += step * axis(keys.up, keys.down);

  core::OperatorInput input;
  input.headset.tracked = true;
  input.headset.R_O_H = yaw_pitch(yaw_, pitch_);
  for (core::Side side : core::kSides) {
    core::HandController& hand = input.hands[core::index(side)];
    hand.tracked = true;
    hand.X_O_C.p = hands_[core::index(side)];
    hand.X_O_C.q = core::Quat{};
  }
  core::HandController& selected = input.hands[core::index(keys.hand)];
  selected.grip = keys.grip;
  selected.menu = keys.menu;
  selected.trigger = keys.trigger;
  const double pad_x = axis(keys.pad_right, keys.pad_left);
  const double pad_y = axis(keys.pad_up, keys.pad_down);
  selected.touchpad = {pad_x, pad_y, pad_x != 0.0 || pad_y != 0.0};
  return input;
}

}  // namespace bodyfollow::gui
