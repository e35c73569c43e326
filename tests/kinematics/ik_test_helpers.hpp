#pragma once
// Shared by the IK tests: iteration-only budgets (no clock, so every result is reproducible)
// FK as a value, and a comfortable arm configuration.
#include <limits>

#include "bodyfollow/kinematics/chain.hpp"
#include "bodyfollow/kinematics/ik_result.hpp"

namespace bodyfollow::testing {

inline kinematics::IkBudget iterations(int n) {
  return kinematics::IkBudget{n, std::numeric_limits<double>::infinity(), {}};
}

inline kinematics::Pose fk(const kinematics::Chain& chain, const kinematics::JointVector& q) {
  kinematics::Pose X;
  chain.forward(q, X);
  return X;
}

// The arm's home-like configuration, away from limits (arm_{side}_1..7).
inline kinematics::JointVector comfortable(const kinematics::Chain& chain) {
  kinematics::JointVector q = chain.mid_range();
  q[1] = 0.3;  // shoulder down a little
  q[3] = 1.2;  // elbow bent
  return q;
}

}  // namespace bodyfollow::testing
