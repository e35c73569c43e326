#include "bodyfollow/sim/pinch_noslip.hpp"

#include <algorithm>
#include <array>
#include <string_view>

#include "bodyfollow/sim/scene_mjcf.hpp"

namespace bodyfollow::sim {
namespace {

// One bit per finger link; the two of a gripper are adjacent bits.
constexpr std::array<std::string_view, 4> kFingerLinks = {
    "gripper_left_left_finger_link", "gripper_left_right_finger_link",
    "gripper_right_left_finger_link", "gripper_right_right_finger_link"};

unsigned char finger_bit(const char* body_name) {
  if (body_name == nullptr) return 0;
  for (std::size_t i = 0; i < kFingerLinks.size(); ++i) {
    if (kFingerLinks[i] == body_name) return static_cast<unsigned char>(1U << i);
  }
  return 0;
}

// Both fingers of one gripper.
bool pinched(unsigned char fingers) {
  return (fingers & 0x3U) == 0x3U || (fingers & 0xcU) == 0xcU;
}

}  // namespace

PinchNoslip::PinchNoslip(const mjModel& m, int iterations)
    : finger_(static_cast<std::size_t>(m.ngeom), 0),
      particle_(static_cast<std::size_t>(m.ngeom), -1),
      model_iterations_(m.opt.noslip_iterations),
      iterations_(std::max(m.opt.noslip_iterations, iterations)) {
  int particles = 0;
  for (int g = 0; g < m.ngeom; ++g) {
    const auto i = static_cast<std::size_t>(g);
    finger_[i] = finger_bit(mj_id2name(&m, mjOBJ_BODY, m.geom_bodyid[g]));
    if (m.geom_contype[g] == kClothParticleContype) particle_[i] = particles++;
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
      if (finger_[a] != 0) std::swap(a, b);  // a: the particle, b: the finger, if any
      if (particle_[a] < 0 || finger_[b] == 0) continue;
      unsigned char& fingers = touched_by_[static_cast<std::size_t>(particle_[a])];
      fingers = static_cast<unsigned char>(fingers | finger_[b]);
      active_ = pinched(fingers);
    }
  }
  m.opt.noslip_iterations = active_ ? iterations_ : model_iterations_;
}

}  // namespace bodyfollow::sim
