#include "drive_time.hpp"

namespace bodyfollow::app {
namespace {

bool coupled(core::Rule rule) {
  switch (rule) {
    case core::Rule::eq2_head_tilt:
    case core::Rule::eq3_head_pan:
    case core::Rule::eq4_arm_height:
    case core::Rule::eq5_arm_reach:
    case core::Rule::eq6_torso_sum:
    case core::Rule::eq7_priority:
      return true;
    default:
      return false;
  }
}

}  // namespace

void DriveTime::add(const core::Explanation& why, double dt) {
  const auto count = [&](const core::CommandExplanation& c, std::size_t positive,
                         std::size_t negative) {
    if (c.value == 0.0) return;
    Seconds* bucket = coupled(c.rule)                  ? &coupled_
                      : c.rule == core::Rule::touchpad ? &touchpad_
                                                       : nullptr;
    if (bucket != nullptr) (*bucket)[c.value > 0.0 ? positive : negative] += dt;
  };
  count(why.base_vx, 0, 1);
  count(why.base_vy, 2, 2);
  count(why.base_wz, 3, 3);
  count(why.torso, 4, 5);
  // A baseline torso press is a step, not a velocity: count the tick it moved.
  if (why.torso.rule == core::Rule::touchpad && why.torso.value == 0.0 &&
      why.torso_terms.step != 0.0) {
    touchpad_[why.torso_terms.step > 0.0 ? 4 : 5] += dt;
  }
}

nlohmann::json DriveTime::json(const Seconds& s) {
  return {{"F", s[0]}, {"B", s[1]}, {"S", s[2]}, {"R", s[3]}, {"U", s[4]}, {"D", s[5]}};
}

}  // namespace bodyfollow::app
