#pragma once
// The controller's whole configuration: one section per part of the step. Defaults are the
// paper's values where it gives them, else the public baseline's, else chosen for TIAGo++
// and said so in the field's doc string (docs/controller.md lists each source).
#include <string>
#include <vector>

#include "bodyfollow/core/arm_config.hpp"
#include "bodyfollow/core/base_config.hpp"
#include "bodyfollow/core/channel_modes.hpp"
#include "bodyfollow/core/config_checks.hpp"
#include "bodyfollow/core/coupling_config.hpp"
#include "bodyfollow/core/head_config.hpp"
#include "bodyfollow/core/input_check_config.hpp"
#include "bodyfollow/core/torso_config.hpp"
#include "bodyfollow/core/touchpad_config.hpp"

namespace bodyfollow::core {

struct ControllerConfig {
  HeadConfig head;
  ArmConfig arms;
  TorsoConfig torso;
  BaseConfig base;
  TouchpadConfig touchpad;
  PerceptionCouplingConfig perception_coupling;
  ManipulationCouplingConfig manipulation_coupling;
  ChannelModes modes;  // the modes at start; Controller::set_modes switches them at run time
  InputCheckConfig input;
  friend bool operator==(const ControllerConfig&, const ControllerConfig&) = default;

  template <class V>
  void describe(V& v) {
    v.section("head", head, "Headset -> head pan/tilt (Algorithm 1, line 5).");
    v.section("arms", arms, "Arm clutch, homing and gripper (Algorithm 1, lines 6-12).");
    v.section("torso", torso, "Torso steps (baseline) and speed v_T (eqs. 2, 4, 6).");
    v.section("base", base, "Base speeds per speed mode (touchpad, eqs. 3, 5).");
    v.section("touchpad", touchpad, "Touchpad press detection (Algorithm 1, lines 13-15).");
    v.section("perception_coupling", perception_coupling,
              "Head -> torso and base rotation (eqs. 2-3).");
    v.section("manipulation_coupling", manipulation_coupling,
              "End effectors -> torso and base translation (eqs. 4-5): the control region.");
    v.section("modes", modes, "Per-channel mode: baseline, coupled or both.");
    v.section("input", input, "Input acceptance: what is rejected with a safe hold.");
  }

  // Rules across sections (each section checks its own inside validate()).
  void check(const std::string& path, std::vector<config::Problem>& out) const {
    const std::string pc = key_path(path, "perception_coupling");
    const double lambda = perception_coupling.activation_ratio;
    require_below(pc, "tilt_center", perception_coupling.tilt_center, "head.tilt_max",
                  head.tilt_max, out);
    require_below(key_path(path, "head"), "tilt_min", head.tilt_min,
                  "perception_coupling.tilt_center", perception_coupling.tilt_center, out);
    require_below(pc, "tilt_hysteresis", perception_coupling.tilt_hysteresis,
                  "half the gap between the eq. 2 thresholds",
                  0.5 * lambda * (head.tilt_max - head.tilt_min), out);
    require_below(pc, "pan_hysteresis", perception_coupling.pan_hysteresis,
                  "half the gap between the eq. 3 thresholds",
                  0.5 * lambda * (head.pan_max - head.pan_min), out);
  }
};

}  // namespace bodyfollow::core
