#pragma once
// The `measures` section: thresholds of the study's measures (`bodyfollow metrics`,
// docs/measures.md). Defaults follow the paper (0.3 m region) and MoveIt Servo's defaults
// (0.1 rad joint-limit margin, condition number 17 where it starts slowing).
#include <string>
#include <vector>

#include "bodyfollow/core/config_schema.hpp"

namespace bodyfollow::config {

struct MeasuresConfig {
  double manipulation_region_radius = 0.3;
  double joint_limit_margin = 0.1;
  double singularity_condition = 17.0;

  template <class V>
  void describe(V& v) {
    v.number("manipulation_region_radius", manipulation_region_radius, "m", 0.01, 5.0,
             "Object manipulation time starts when the end effector enters the ball of this "
             "radius around the target: the object for a grasp, the target region's centre for "
             "a place (paper, Sec. IV: 0.3 m).");
    v.number("joint_limit_margin", joint_limit_margin, "rad", 0.0, 1.0,
             "An arm is near a joint limit while any of its joints is within this distance of "
             "its lower or upper URDF limit; each rising edge is one joint-limit event (MoveIt "
             "Servo default: 0.1 rad).");
    v.number("singularity_condition", singularity_condition, "", 1.0, 1e6,
             "An arm is near a singularity while the condition number kappa = sigma_max / "
             "sigma_min of its 6x7 Jacobian (torso_lift_link to arm tool link) is above this; "
             "each rising edge is one singularity event (MoveIt Servo starts slowing at "
             "17).");
  }
};

}  // namespace bodyfollow::config
