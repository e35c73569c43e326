#pragma once
// Summary the safety / world layer hands the controller each tick (a later issue fills it).
#include <cstdint>

namespace bodyfollow::core {

// Paper, Sec. III-B: fast in the open centre of the workspace, slow near the surroundings.
// Selects the base speeds alpha_M * omega_b (eq. 3) and the translation speeds (eq. 5).
enum class BaseSpeedMode : std::uint8_t { fast = 0, slow = 1 };

// Motions the safety layer forbids this tick (paper, Sec. III-C: motion toward an obstacle
// is zeroed while every other direction stays allowed). Base directions in base_footprint.
struct MotionBlocks {
  bool forward = false;     // +vx
  bool backward = false;    // -vx
  bool left = false;        // +vy
  bool right = false;       // -vy
  bool turn_left = false;   // +wz
  bool turn_right = false;  // -wz
  bool torso_up = false;
  bool torso_down = false;
  friend bool operator==(const MotionBlocks&, const MotionBlocks&) = default;
};

struct Perception {
  BaseSpeedMode base_mode = BaseSpeedMode::fast;
  MotionBlocks blocked;
  friend bool operator==(const Perception&, const Perception&) = default;
};

}  // namespace bodyfollow::core
