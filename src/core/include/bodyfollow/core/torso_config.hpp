#pragma once
// Torso: touchpad steps (baseline) and coupled speed v_T (eqs. 2, 4, 6).
#include <string>
#include <vector>

#include "bodyfollow/core/config_checks.hpp"

namespace bodyfollow::core {

struct TorsoConfig {
  double speed = 0.07;
  double step = 0.05;
  double min_position = 0.07;
  double max_position = 0.35;
  friend bool operator==(const TorsoConfig&, const TorsoConfig&) = default;

  template <class V>
  void describe(V& v) {
    v.number("speed", speed, "m/s", 0.001, 0.07,
             "Torso speed v_T of eqs. 2, 4 and 6 (the paper gives no number; TIAGo's "
             "torso_lift_joint velocity limit, 0.07 m/s, is the bound and the default).");
    v.number("step", step, "m", 0.001, 0.35,
             "Baseline: torso travel per right-touchpad up/down press (paper: 0.05 m).");
    v.number("min_position", min_position, "m", 0.0, 0.35,
             "Lowest torso target: below it only upward motion is commanded (public baseline "
             "guard 0.07 m, keeping the arms clear of the base).");
    v.number("max_position", max_position, "m", 0.0, 0.35,
             "Highest torso target (torso_lift_joint upper limit 0.35 m).");
  }

  void check(const std::string& path, std::vector<config::Problem>& out) const {
    require_below(path, "min_position", min_position, "max_position", max_position, out);
  }
};

}  // namespace bodyfollow::core
