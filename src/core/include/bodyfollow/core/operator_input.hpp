#pragma once
// What the operator's devices report in one tick (transport-neutral plain values).
//
// Frame O ("operator"): the input adapter (XR, desktop, synthetic, replay) converts device
// poses into O before they reach the controller: x forward, y left, z up, metres, origin
// fixed in the room. The identity orientation looks along +x with +z up. O's axes are taken
// as aligned with base_footprint's, so a controller displacement along O's +x moves the
// end-effector target forward in the robot base frame (docs/controller.md, "Frames").
#include <array>

#include "bodyfollow/core/geometry.hpp"

namespace bodyfollow::core {

// Touchpad (or thumbstick) of a hand controller: x to the right, y up, each in [-1, 1].
struct Touchpad {
  double x = 0.0;
  double y = 0.0;
  bool pressed = false;  // clicked down (a touch alone is not a press)
  friend bool operator==(const Touchpad&, const Touchpad&) = default;
};

struct HandController {
  bool tracked = false;  // X_O_C is valid this tick; when false it is neither used nor checked
  Pose X_O_C;            // controller pose in O
  // Button levels this tick (held = true); the controller detects the press edges itself.
  bool grip = false;     // clutch: toggles arm control active / paused
  bool menu = false;     // sends the arm home, then pauses it
  bool trigger = false;  // toggles the gripper (while the arm is active)
  Touchpad touchpad;     // left: base translation; right: torso up/down, base rotation
  friend bool operator==(const HandController&, const HandController&) = default;
};

struct Headset {
  bool tracked = false;  // R_O_H is valid this tick; when false the head holds its target
  Quat R_O_H;            // headset orientation in O (its own x forward, y left, z up)
  friend bool operator==(const Headset&, const Headset&) = default;
};

struct OperatorInput {
  Headset headset;
  std::array<HandController, kSideCount> hands;  // indexed by Side
  friend bool operator==(const OperatorInput&, const OperatorInput&) = default;
};

}  // namespace bodyfollow::core
