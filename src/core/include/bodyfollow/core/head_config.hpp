#pragma once
// Headset -> head pan/tilt mapping (Algorithm 1, line 5; paper Sec. III-A).
#include <string>
#include <vector>

#include "bodyfollow/core/config_checks.hpp"

namespace bodyfollow::core {

struct HeadConfig {
  double pitch_offset = 0.52;  // tilt = headset elevation - pitch_offset
  double pan_min = -1.24;
  double pan_max = 1.24;
  double tilt_min = -0.98;
  double tilt_max = 0.72;
  double filter_time_constant = 0.0;  // 0: no filter
  friend bool operator==(const HeadConfig&, const HeadConfig&) = default;

  template <class V>
  void describe(V& v) {
    v.number("pitch_offset", pitch_offset, "rad", 0.0, 1.0,
             "Downward offset: tilt = headset elevation - pitch_offset, so a level headset "
             "looks 30 deg down into the manipulation workspace (paper: 30 deg; public "
             "baseline: 0.52 rad).");
    v.number("pan_min", pan_min, "rad", -1.309, 0.0,
             "Lowest pan target (turned right). Public baseline -1.24 rad: the URDF limit "
             "-1.309 less the 0.07 rad soft-limit margin. Also theta_p bound of eq. 3.");
    v.number("pan_max", pan_max, "rad", 0.0, 1.309,
             "Highest pan target (turned left). Public baseline 1.24 rad (URDF 1.309 - 0.07).");
    v.number("tilt_min", tilt_min, "rad", -1.0472, 0.0,
             "Lowest tilt target (looking down). Public baseline -0.98 rad (URDF -1.047 + "
             "0.07). The lower theta_t bound of eq. 2.");
    v.number("tilt_max", tilt_max, "rad", 0.0, 0.7854,
             "Highest tilt target (looking up). Public baseline 0.72 rad (URDF 0.785 - 0.07). "
             "The upper theta_t bound of eq. 2.");
    v.number("filter_time_constant", filter_time_constant, "s", 0.0, 2.0,
             "First-order low-pass on the pan/tilt targets; 0 turns it off (the paper "
             "describes no filter).");
  }

  void check(const std::string& path, std::vector<config::Problem>& out) const {
    require_below(path, "pan_min", pan_min, "pan_max", pan_max, out);
    require_below(path, "tilt_min", tilt_min, "tilt_max", tilt_max, out);
  }
};

}  // namespace bodyfollow::core
