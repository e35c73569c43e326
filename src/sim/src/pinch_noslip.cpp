#include "bodyfollow/sim/pinch_noslip.hpp"

#include <algorithm>
#include <cstdint>

#include "bodyfollow/sim/gripper_fingers.hpp"
#include "bodyfollow/sim/scene_mjcf.hpp"

namespace bodyfollow::sim {

PinchNoslip::PinchNoslip(const mjModel& m, int iterations)
    : finger_(finger_of_geoms(m, "PinchNoslip")),
      particle_(static_cast<std::size_t>(m.ngeom), -1),
      model_iterations_(m.opt.noslip_iterations),
      iterations_(std::max(m.opt.noslip_iterations, iterations)) {
  int particles = 0;
  for (int g = 0; g < m.ngeom; ++g) {
    if (m.geom_contype[g] == kClothParticleContype)
      particle_[static_cast<std::size_t>(g)] = particles++;
  }
  touched_by_.assign(static_cast<std::size_t>(particles), 0);
}

void PinchNoslip::update(mjModel& m, const mjData& d) {
  active_ = false;
  if (iterations_ > model_iterations_ && !touched_by_.empty()) {
    std::fill(touched_by_.begin(), touched_by_.end(), 0);
    for (int c = 0; c < d.ncon && !active_; ++c) {
      auto a = static_cast<std::size_t>(d.contact[c].geom1);
      auto b = static_cast<std::size_t>(d.contact[c].geom2);
      if (finger_[a] >= 0) std::swap(a, b);  // a: the particle, b: the finger, if any
      if (particle_[a] < 0 || finger_[b] < 0) continue;
      unsigned char& fingers = touched_by_[static_cast<std::size_t>(particle_[a])];
      fingers = static_cast<unsigned char>(fingers | finger_bit(finger_[b]));
      active_ = both_fingers(fingers, 0) || both_fingers(fingers, 1);
    }
  }
  m.opt.noslip_iterations = active_ ? iterations_ : model_iterations_;
}

}  // namespace bodyfollow::sim
