#pragma once
// Base speeds per speed mode (touchpad commands and eqs. 3, 5).
#include <string>
#include <vector>

#include "bodyfollow/core/config_checks.hpp"
#include "bodyfollow/core/perception.hpp"

namespace bodyfollow::core {

struct BaseConfig {
  double translation_speed_fast = 0.10;
  double translation_speed_slow = 0.03;
  double rotation_speed_fast = 0.31;
  double rotation_speed_slow = 0.11;
  friend bool operator==(const BaseConfig&, const BaseConfig&) = default;

  template <class V>
  void describe(V& v) {
    v.number("translation_speed_fast", translation_speed_fast, "m/s", 0.0, 1.0,
             "Base translation speed in fast mode: touchpad, and v_x, v_y of eq. 5 (public "
             "baseline 0.10 m/s; the paper gives v_x, v_y no number). Omni base limit 1.0.");
    v.number("translation_speed_slow", translation_speed_slow, "m/s", 0.0, 1.0,
             "Base translation speed in slow mode, near obstacles (public baseline 0.03 m/s).");
    v.number("rotation_speed_fast", rotation_speed_fast, "rad/s", 0.0, 1.396,
             "Base rotation speed in fast mode: touchpad, and alpha_M * omega_b of eq. 3 "
             "(public baseline 0.31 rad/s). TIAGo++ omni limit 1.396 rad/s.");
    v.number("rotation_speed_slow", rotation_speed_slow, "rad/s", 0.0, 1.396,
             "Base rotation speed in slow mode (public baseline 0.11 rad/s).");
  }

  void check(const std::string& path, std::vector<config::Problem>& out) const {
    if (translation_speed_slow > translation_speed_fast) {
      require_below(path, "translation_speed_slow", translation_speed_slow,
                    "translation_speed_fast", translation_speed_fast, out);
    }
    if (rotation_speed_slow > rotation_speed_fast) {
      require_below(path, "rotation_speed_slow", rotation_speed_slow, "rotation_speed_fast",
                    rotation_speed_fast, out);
    }
  }

  [[nodiscard]] double translation_speed(BaseSpeedMode mode) const {
    return mode == BaseSpeedMode::slow ? translation_speed_slow : translation_speed_fast;
  }
  [[nodiscard]] double rotation_speed(BaseSpeedMode mode) const {
    return mode == BaseSpeedMode::slow ? rotation_speed_slow : rotation_speed_fast;
  }
};

}  // namespace bodyfollow::core
