#pragma once
// Shared by the IK tests: iteration-only budgets (no clock, so every result is reproducible)
// and FK as a value.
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

}  // namespace bodyfollow::testing
