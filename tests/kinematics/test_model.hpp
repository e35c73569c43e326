#pragma once
// The shipped robot model and seeded random configurations, for kinematics tests.
#include <random>

#include "bodyfollow/kinematics/robot_model.hpp"

namespace bodyfollow::testing {

inline const kinematics::RobotModel& tiago_model() {
  static const kinematics::RobotModel model = kinematics::RobotModel::from_urdf_file(
      std::string(BODYFOLLOW_SOURCE_DIR) + "/models/tiago_dual_omni/tiago_dual_omni.urdf");
  return model;
}

// Uniform within the chain's limits (continuous joints: within ±π).
inline kinematics::JointVector random_configuration(const kinematics::Chain& chain,
                                                    std::mt19937_64& rng) {
  kinematics::JointVector q(chain.dof());
  for (int i = 0; i < chain.dof(); ++i) {
    const auto& l = chain.limits()[static_cast<std::size_t>(i)];
    const double lo = std::isfinite(l.lower) ? l.lower : -3.141592653589793;
    const double hi = std::isfinite(l.upper) ? l.upper : 3.141592653589793;
    q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

}  // namespace bodyfollow::testing
