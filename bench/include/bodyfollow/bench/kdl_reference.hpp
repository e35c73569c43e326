#pragma once
// KDL built from the same parsed URDF joints, as the independent comparison for our FK,
// Jacobian and IK (tests and benchmarks only; no module depends on KDL).
#include <kdl/chain.hpp>
#include <string_view>

#include "bodyfollow/kinematics/robot_model.hpp"

namespace bodyfollow::bench {

// The KDL chain from `root` to `tip`, one KDL segment per URDF joint on the path (fixed
// joints included), in the URDF convention: joint origin, then motion about the joint axis.
[[nodiscard]] KDL::Chain make_kdl_chain(const kinematics::RobotModel& model, std::string_view root,
                                        std::string_view tip);

}  // namespace bodyfollow::bench
