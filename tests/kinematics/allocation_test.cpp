// FK, Jacobian and manipulability never touch the heap (they run at control rate).
#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "bodyfollow/kinematics/named_chains.hpp"
#include "test_model.hpp"

namespace bodyfollow::kinematics {
namespace {

TEST(KinematicsAllocations, FkJacobianAndManipulabilityAllocateNothing) {
  const Chain chain = named_chain(testing::tiago_model(), "right_body");
  std::mt19937_64 rng(5);
  const JointVector q = testing::random_configuration(chain, rng);
  Pose X;
  Jacobian J;
  std::array<Pose, kMaxChainDof + 1> frames;
  double sink = 0.0;

  const bodyfollow::testing::AllocationScope scope;
  for (int i = 0; i < 100; ++i) {
    chain.forward(q, X);
    chain.forward_and_jacobian(q, X, J);
    chain.forward_all(q, frames);
    sink += manipulability(J).condition + (chain.within_limits(q) ? 1.0 : 0.0);
    sink += chain.mid_range()[0];
  }
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(KinematicsAllocations, CounterSeesAnAllocation) {
  // Guards the guard: the counter must notice a real allocation.
  const bodyfollow::testing::AllocationScope scope;
  auto* p = new int(3);
  EXPECT_EQ(scope.allocations(), 1u);
  delete p;
}

}  // namespace
}  // namespace bodyfollow::kinematics
