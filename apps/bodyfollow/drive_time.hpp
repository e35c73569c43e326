#pragma once
// Time each body channel was driven, by direction (F, B, S, R, U, D as the paper reports
// them), split into coupled control (eqs. 2-7) and touchpad use, from the explanation record.
#include <array>
#include <nlohmann/json.hpp>

#include "bodyfollow/core/explanation.hpp"

namespace bodyfollow::app {

class DriveTime {
 public:
  void add(const core::Explanation& why, double dt);
  [[nodiscard]] nlohmann::json coupled_json() const { return json(coupled_); }
  [[nodiscard]] nlohmann::json touchpad_json() const { return json(touchpad_); }

 private:
  // F, B, S (either side), R (either way), U, D
  using Seconds = std::array<double, 6>;
  static nlohmann::json json(const Seconds& s);
  Seconds coupled_{};
  Seconds touchpad_{};
};

}  // namespace bodyfollow::app
