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

// a * b (Hamilton product): b applied in a's frame.
core::Quat multiply(const core::Quat& a, const core::Quat& b) {
  return {
      a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

// Rotation by the vector w (axis * angle, rad).
core::Quat rotation(double wx, double wy, double wz) {
  const double angle = std::sqrt(wx * wx + wy * wy + wz * wz);
  if (angle < 1e-12) return {};
  const double s = std::sin(0.5 * angle) / angle;
  return {std::cos(0.5 * angle), s * wx, s * wy, s * wz};
}

core::Quat normalized(const core::Quat& q) {
  const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {q.w / n, q.x / n, q.y / n, q.z / n};
}

double axis(bool positive, bool negative) {
  return (positive ? 1.0 : 0.0) - (negative ? 1.0 : 0.0);
}

}  // namespace

DesktopInput::DesktopInput(const DesktopInputConfig& config) : config_(config) {
  for (core::Side side : core::kSides)
    hands_[core::index(side)].p = config.hand_start[core::index(side)];
}

core::OperatorInput DesktopInput::step(const DesktopKeys& keys, double dt) {
  yaw_ += keys.look_yaw;
  pitch_ = std::clamp(pitch_ + keys.look_pitch, -config_.pitch_limit, config_.pitch_limit);

  core::Pose& X_O_C = hands_[core::index(keys.hand)];
  const double step = config_.hand_speed * std::max(0.0, dt);
  X_O_C.p.x += step * axis(keys.forward, keys.back);
  X_O_C.p.y += step * axis(keys.left, keys.right);
  X_O_C.p.z += step * axis(keys.up, keys.down);
  // About the controller's own axes: x forward (roll), y left (pitch; up = about -y), z up.
  const double turn = config_.hand_rate * std::max(0.0, dt);
  const core::Quat dq = rotation(turn * axis(keys.roll_right, keys.roll_left),
                                 turn * axis(keys.pitch_down, keys.pitch_up),
                                 turn * axis(keys.yaw_left, keys.yaw_right));
  X_O_C.q = normalized(multiply(X_O_C.q, dq));

  core::OperatorInput input;
  input.headset.tracked = true;
  input.headset.R_O_H = yaw_pitch(yaw_, pitch_);
  for (core::Side side : core::kSides) {
    core::HandController& hand = input.hands[core::index(side)];
    hand.tracked = true;
    hand.X_O_C = hands_[core::index(side)];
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
