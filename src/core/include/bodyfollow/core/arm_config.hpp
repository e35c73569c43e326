#pragma once
// Arm clutch, homing and gripper (Algorithm 1, lines 6-12; paper Sec. III-A).
#include <array>

#include "bodyfollow/core/robot_state.hpp"

namespace bodyfollow::core {

struct ArmConfig {
  double translation_scale = 1.0;
  bool follow_rotation = true;
  bool target_follows_torso = true;
  ArmJoints home{-1.1, 1.4679, 2.714, 1.7095, -1.5708, 1.3898, 0.0};
  double home_tolerance = 0.02;
  double home_timeout = 10.0;
  double home_speed = 0.4;
  friend bool operator==(const ArmConfig&, const ArmConfig&) = default;

  template <class V>
  void describe(V& v) {
    v.number("translation_scale", translation_scale, "", 0.1, 10.0,
             "End-effector displacement per metre of controller displacement since the clutch "
             "engaged (public baseline: 1, target = EE at activation + controller "
             "displacement).");
    v.flag("follow_rotation", follow_rotation,
           "The target orientation also follows the controller's rotation since activation "
           "(relative, like the translation); false holds the orientation latched at "
           "activation.");
    v.flag("target_follows_torso", target_follows_torso,
           "The target rides with the torso (moves up by the torso's travel since activation), "
           "as the public baseline's IK chain from torso_lift_link does; false keeps it fixed "
           "in base_footprint.");
    v.numbers("home", home, "rad", -3.1416, 3.927,
              "Joint goal of the menu button, arm_{side}_1..7 (TIAGo++ final 'home' tuck "
              "motion of PAL's motions file; both arms take the same values).");
    v.number("home_tolerance", home_tolerance, "rad", 0.001, 0.5,
             "Homing ends (arm paused) when every joint is this close to its home value "
             "(TIAGo's arm trajectory goal tolerance 0.02 rad).");
    v.number("home_timeout", home_timeout, "s", 0.5, 120.0,
             "Homing ends (arm paused, reported) after this long even if not home (PAL's home "
             "motion takes 4.5 s; not in the paper).");
    v.number("home_speed", home_speed, "", 0.05, 1.0,
             "Homing is one synchronised joint-space move, as play_motion interpolates: every "
             "joint along the straight line to home, the one that needs longest at this "
             "fraction of its velocity limit (safety.joints.arm_velocity). Chosen: the "
             "simulated arm's servos follow a target moving at 0.4 of the URDF limits; at 1 "
             "the shoulder lagged at half its limit and the joints fell out of step.");
  }
};

}  // namespace bodyfollow::core
