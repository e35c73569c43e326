#pragma once
// The `robot` section: which robot model to load and how fast the control loop runs.
#include <string>

namespace bodyfollow::config {

struct RobotConfig {
  std::string urdf = "models/tiago_dual_omni/tiago_dual_omni.urdf";
  int control_rate = 100;  // Hz

  template <class V>
  void describe(V& v) {
    v.text("urdf", urdf,
           "Robot model (URDF) file, relative to the data folder ($BODYFOLLOW_DATA_DIR if set, "
           "else the source tree).");
    v.integer("control_rate", control_rate, "Hz", 10, 1000,
              "Rate of the control loop: how often operator input is turned into robot "
              "commands.");
  }
};

}  // namespace bodyfollow::config
