#pragma once
// Working storage of the safety layer's base filter, owned by SafetyLayer and sized once so
// that a tick allocates nothing (not part of the interface; the layer's only user is itself).
#include <cstddef>

#include "bodyfollow/core/safety_world.hpp"

namespace bodyfollow::core {

// A laser point within the slow distance of the base footprint.
struct LaserCandidate {
  PlanarPoint p;           // the point in B
  double clearance = 0.0;  // m from the footprint rectangle
  PlanarPoint toward;      // unit direction from the nearest footprint point q toward p
  PlanarPoint q;           // that nearest footprint point
  bool shadowed = false;   // a nearer point of the same surface constrains instead
};
inline constexpr std::size_t kMaxLaserCandidates = 1024;

}  // namespace bodyfollow::core
