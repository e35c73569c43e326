#pragma once
// Parameters of the two coupling policies of coupled egocentric control (paper Sec. III-D):
// perception-centred (head -> torso, base rotation; eqs. 2-3) and manipulation-centred
// (end effectors -> torso, base translation; eqs. 4-5).
#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "bodyfollow/core/config_checks.hpp"

namespace bodyfollow::core {

struct PerceptionCouplingConfig {
  double activation_ratio = 0.5;
  double tilt_center = 0.0;
  double tilt_hysteresis = 0.0;
  double pan_hysteresis = 0.0;
  friend bool operator==(const PerceptionCouplingConfig&,
                         const PerceptionCouplingConfig&) = default;

  template <class V>
  void describe(V& v) {
    v.number("activation_ratio", activation_ratio, "", 0.05, 1.0,
             "lambda_theta of eqs. 2-3: a threshold sits at this fraction of the head range's "
             "bound in its direction (paper: 0.5).");
    v.number("tilt_center", tilt_center, "rad", -1.0472, 0.7854,
             "Tilt from which the eq. 2 thresholds are measured: thresholds at tilt_center + "
             "lambda (bound - tilt_center). Paper: 0 (eq. 2 as written). With the 0.52 rad "
             "pitch offset a level headset maps to tilt -0.52, past the lower threshold "
             "-0.49; -0.52 measures from the level gaze instead (docs/controller.md).");
    v.number("tilt_hysteresis", tilt_hysteresis, "rad", 0.0, 0.5,
             "Once eq. 2 fires it stays on until the tilt is this far back inside its "
             "threshold (paper: none, 0).");
    v.number("pan_hysteresis", pan_hysteresis, "rad", 0.0, 0.5,
             "Hysteresis band of eq. 3 (paper: none, 0).");
  }
};

// Which end-effector position the manipulation-centred rules read.
enum class ArmSignal : std::uint8_t {
  target = 0,    // this tick's target: reacts even where IK cannot follow (out of reach)
  measured = 1,  // RobotState X_B_EE: what the arm actually reached
};
inline constexpr std::array<std::string_view, 2> kArmSignalNames{"target", "measured"};

// The manipulation-centred control region of eqs. 4-5, in base_footprint (the paper's
// "robot base frame"; x forward, y left, z up from the floor). The paper gives no numbers;
// the defaults are chosen for TIAGo++ (docs/controller.md, "Workspace region"): both
// home-pose grasp frames, about (0.174, +-0.22, 0.691) with the torso at 0.15, lie inside.
struct ManipulationCouplingConfig {
  double x_min = 0.10;
  double x_max = 0.70;
  double y_min = -0.50;
  double y_max = 0.50;
  double z_min = 0.50;
  double z_max = 1.00;
  double hysteresis = 0.0;
  ArmSignal signal = ArmSignal::target;
  friend bool operator==(const ManipulationCouplingConfig&,
                         const ManipulationCouplingConfig&) = default;

  template <class V>
  void describe(V& v) {
    v.number("x_min", x_min, "m", -1.0, 1.5,
             "Below it an active end effector drives the base backward (eq. 5). Not in the "
             "paper; 0.10 m in base_footprint, just behind the home grasp frames (x 0.17), "
             "i.e. a hand pulled in against the body.");
    v.number("x_max", x_max, "m", -1.0, 1.5,
             "Above it the base drives forward (eq. 5). Not in the paper; 0.70 m, about 0.74 m "
             "ahead of the shoulders (x -0.036), 78 % of the arm's 0.94 m from shoulder to "
             "grasp frame: before it straightens into a singularity, and 0.15 m past the edge "
             "of a table the base may come to (front 0.36 m + safety stop 0.15 m + 0.04 m).");
    v.number("y_min", y_min, "m", -1.5, 1.5,
             "Below it the base drives right (eq. 5). Not in the paper; -0.50 m, about "
             "0.31 m outboard of the right shoulder (y -0.19).");
    v.number("y_max", y_max, "m", -1.5, 1.5,
             "Above it the base drives left (eq. 5). Not in the paper; 0.50 m, about 0.31 m "
             "outboard of the left shoulder (y 0.19).");
    v.number("z_min", z_min, "m", 0.0, 2.0,
             "Below it the torso lowers (eq. 4). Not in the paper; 0.50 m above the floor, "
             "about 0.35 m below the shoulders at torso 0.15 (z 0.845): low shelves.");
    v.number("z_max", z_max, "m", 0.0, 2.0,
             "Above it the torso rises (eq. 4). Not in the paper; 1.00 m, about 0.15 m above "
             "the shoulders at torso 0.15: upper shelves. Tables (0.7-0.8 m) sit inside.");
    v.number("hysteresis", hysteresis, "m", 0.0, 0.2,
             "Once a boundary of eqs. 4-5 fires it stays on until the end effector is this "
             "far back inside (paper: none, 0).");
    v.choice("signal", signal, kArmSignalNames,
             "End-effector position the rules read: this tick's target (default: pushing a "
             "hand beyond reach still moves the body) or the measured pose.");
  }

  void check(const std::string& path, std::vector<config::Problem>& out) const {
    require_below(path, "x_min", x_min, "x_max", x_max, out);
    require_below(path, "y_min", y_min, "y_max", y_max, out);
    require_below(path, "z_min", z_min, "z_max", z_max, out);
    const double narrowest = std::min({x_max - x_min, y_max - y_min, z_max - z_min});
    if (narrowest > 0.0) {  // an inverted axis is reported above; no second problem from it
      require_below(path, "hysteresis", hysteresis, "half the narrowest region width",
                    0.5 * narrowest, out);
    }
  }
};

}  // namespace bodyfollow::core
