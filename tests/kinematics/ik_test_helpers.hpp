#pragma once
// Shared by the IK tests: iteration-only budgets (no clock, so every result is reproducible)
// FK as a value, a comfortable arm configuration, and the tracking step's limits checked.
#include <gtest/gtest.h>

#include <cmath>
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

// A tracking step from `from` to `to` over dt: no joint past a limit, none faster than its
// velocity limit.
inline void expect_within_limits_and_speed(const kinematics::Chain& chain,
                                           const kinematics::JointVector& from,
                                           const kinematics::JointVector& to, double dt, int step) {
  ASSERT_TRUE(chain.within_limits(to)) << "step " << step;
  for (int i = 0; i < chain.dof(); ++i) {
    const double max_step = chain.limits()[static_cast<std::size_t>(i)].velocity * dt;
    EXPECT_LE(std::abs(to[i] - from[i]), max_step * (1 + 1e-12) + 1e-15)
        << "joint " << i << " at step " << step;
  }
}

}  // namespace bodyfollow::testing
