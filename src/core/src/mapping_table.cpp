#include "bodyfollow/core/mapping_table.hpp"

#include <cstdio>
#include <string_view>

#include "bodyfollow/core/names.hpp"
#include "perception_coupling.hpp"

namespace bodyfollow::core {
namespace {

// At most three decimals, at least two: 0.07, 1.00, 0.615.
std::string num(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", x);
  std::string s(buffer);
  if (s.size() > 1 && s.back() == '0') s.pop_back();
  return s;
}

std::string speeds(double fast, double slow, std::string_view unit) {
  return num(fast) + " / " + num(slow) + " " + std::string(unit) + " (fast / slow)";
}

std::string mode_name(ChannelMode mode) {
  return std::string(to_string(mode));
}

}  // namespace

MappingTable mapping_table(const ControllerConfig& c, const ChannelModes& modes) {
  const HeadConfig& h = c.head;
  const TiltThresholds tilt = tilt_thresholds(c.perception_coupling, h);
  const double lambda = c.perception_coupling.activation_ratio;
  const ManipulationCouplingConfig& w = c.manipulation_coupling;
  const std::string vt = num(c.torso.speed) + " m/s";
  const std::string v = speeds(c.base.translation_speed_fast, c.base.translation_speed_slow, "m/s");
  const std::string om = speeds(c.base.rotation_speed_fast, c.base.rotation_speed_slow, "rad/s");

  MappingTable t;
  t.rows.push_back(
      {"Head",
       "direct",
       {"headset pose: pan = yaw, tilt = elevation - " + num(h.pitch_offset) + " rad",
        "clamped to pan [" + num(h.pan_min) + ", " + num(h.pan_max) + "], tilt [" +
            num(h.tilt_min) + ", " + num(h.tilt_max) + "] rad",
        h.filter_time_constant > 0.0
            ? "low-pass, time constant " + num(h.filter_time_constant) + " s"
            : "no filter"},
       {"direct control, as baseline; head pitch/yaw also drives torso (eq. 2) and base "
        "rotation (eq. 3)"}});
  t.rows.push_back({"Arms",
                    "direct",
                    {"controller pose: grip toggles active / paused; target = EE at activation + " +
                         num(c.arms.translation_scale) + " x controller displacement" +
                         (c.arms.follow_rotation ? ", rotation relative" : ", orientation held") +
                         (c.arms.target_follows_torso ? ", riding with the torso" : ""),
                     "menu: home (tolerance " + num(c.arms.home_tolerance) + " rad, timeout " +
                         num(c.arms.home_timeout) + " s), then paused; trigger: gripper toggle"},
                    {"direct control, as baseline; each active arm's end effector (" +
                     std::string(kArmSignalNames[static_cast<std::size_t>(w.signal)]) +
                     ") also drives torso (eq. 4) and base translation (eq. 5)"}});
  t.rows.push_back({"Torso",
                    mode_name(modes.torso),
                    {"right touchpad up/down: +-" + num(c.torso.step) + " m per press, within [" +
                     num(c.torso.min_position) + ", " + num(c.torso.max_position) + "] m"},
                    {"eq. 2: tilt > " + num(tilt.upper) + " rad -> +" + vt + ", tilt < " +
                         num(tilt.lower) + " rad -> -" + vt + " (lambda " + num(lambda) + ")",
                     "eq. 4: z_ee > " + num(w.z_max) + " m -> +" + vt + ", z_ee < " + num(w.z_min) +
                         " m -> -" + vt + " (per active arm)",
                     "eq. 6: sum saturated to +-" + vt + ", within [" + num(c.torso.min_position) +
                         ", " + num(c.torso.max_position) + "] m"}});
  t.rows.push_back({"Base rotation",
                    mode_name(modes.base_rotation),
                    {"right touchpad left/right: " + om},
                    {"eq. 3: pan > " + num(lambda * h.pan_max) + " rad -> left, pan < " +
                     num(lambda * h.pan_min) + " rad -> right, at " + om}});
  t.rows.push_back({"Base forward/backward",
                    mode_name(modes.base_forward_backward),
                    {"left touchpad up/down (and diagonals): " + v},
                    {"eq. 5: x_ee > " + num(w.x_max) + " m -> forward, x_ee < " + num(w.x_min) +
                     " m -> backward, at " + v}});
  t.rows.push_back({"Base sideways",
                    mode_name(modes.base_sideways),
                    {"left touchpad left/right (and diagonals): " + v},
                    {"eq. 5: y_ee > " + num(w.y_max) + " m -> left, y_ee < " + num(w.y_min) +
                         " m -> right, at " + v,
                     "eq. 7: one direction at a time, backward > sideways > forward; opposing "
                     "sideways candidates hold"}});

  t.notes = {
      "Frames: end-effector positions in base_footprint (x forward, y left, z up from the "
      "floor); the workspace region x [" +
          num(w.x_min) + ", " + num(w.x_max) + "], y [" + num(w.y_min) + ", " + num(w.y_max) +
          "], z [" + num(w.z_min) + ", " + num(w.z_max) + "] m.",
      "Touchpad: a press counts when |axis| > " + num(c.touchpad.dead_zone) +
          "; one axis wins when it exceeds the other by " + num(c.touchpad.dominance) +
          "; torso steps fire on the press edge.",
      "Hysteresis: tilt " + num(c.perception_coupling.tilt_hysteresis) + " rad, pan " +
          num(c.perception_coupling.pan_hysteresis) + " rad, region " + num(w.hysteresis) +
          " m (0: the paper's thresholds exactly).",
      "Modes: baseline = touchpad only; coupled = coupling only; both = coupling, the "
      "touchpad overriding it while pressed.",
  };
  return t;
}

}  // namespace bodyfollow::core
