#pragma once
// The desktop operator's input mapping: keys and mouse-look -> the same OperatorInput a
// headset and two hand controllers produce (issue 6, "Desktop operator").
//
// Device-neutral on purpose: a window (DesktopWindow, SDL2) fills DesktopKeys from its
// key and mouse state each tick; tests drive it with scripted key sequences. Pure and
// allocation-free: time is an input.
#include <array>

#include "bodyfollow/core/operator_input.hpp"

namespace bodyfollow::gui {

// What is held this tick, plus the mouse motion since the last tick.
struct DesktopKeys {
  double look_yaw = 0.0;                // rad, mouse x since last tick (positive: look left)
  double look_pitch = 0.0;              // rad, mouse y since last tick (positive: look up)
  core::Side hand = core::Side::right;  // the controller the keys below act on
  // Move the selected controller in O (W/S forward/back, A/D left/right, R/F up/down).
  bool forward = false, back = false, left = false, right = false, up = false, down = false;
  // Rotate the selected controller about its own axes (J/L yaw, I/K pitch, U/O roll).
  bool yaw_left = false, yaw_right = false, pitch_up = false, pitch_down = false;
  bool roll_left = false, roll_right = false;
  // Its buttons (G grip, M menu, T trigger) and touchpad directions (arrow keys, pressed).
  bool grip = false, menu = false, trigger = false;
  bool pad_up = false, pad_down = false, pad_left = false, pad_right = false;
};

struct DesktopInputConfig {
  double hand_speed = 0.25;  // m/s of a virtual controller while its key is held
  double pitch_limit = 1.3;  // rad, virtual headset pitch clamp
  double hand_rate = 0.8;    // rad/s of a virtual controller while a rotation key is held
  // Where the virtual controllers start, in O (about where hands rest in front of a body).
  std::array<core::Vec3, core::kSideCount> hand_start{{{0.35, 0.20, 0.90}, {0.35, -0.20, 0.90}}};
};

class DesktopInput {
 public:
  explicit DesktopInput(const DesktopInputConfig& config = {});

  // One tick of dt seconds: integrates the held movement keys and the mouse-look, and
  // reports every device as tracked. The controllers start level, pointing forward, and
  // turn only while a rotation key is held.
  [[nodiscard]] core::OperatorInput step(const DesktopKeys& keys, double dt);

  [[nodiscard]] double yaw() const { return yaw_; }
  [[nodiscard]] double pitch() const { return pitch_; }
  [[nodiscard]] const core::Vec3& hand_position(core::Side s) const {
    return hands_[core::index(s)].p;
  }
  [[nodiscard]] const core::Quat& hand_orientation(core::Side s) const {
    return hands_[core::index(s)].q;
  }

 private:
  DesktopInputConfig config_;
  double yaw_ = 0.0;
  double pitch_ = 0.0;
  std::array<core::Pose, core::kSideCount> hands_;  // X_O_C of each controller
};

}  // namespace bodyfollow::gui
