// Our FK and Jacobian agree with KDL's solvers on the same URDF, to 1e-9.
#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include "bodyfollow/bench/kdl_reference.hpp"
#include "bodyfollow/kinematics/named_chains.hpp"
#include "test_model.hpp"

namespace bodyfollow::kinematics {
namespace {

class KdlAgreementTest : public ::testing::TestWithParam<ChainSpec> {};

TEST_P(KdlAgreementTest, FkAndJacobianMatchKdlWithin1e9) {
  const RobotModel& model = testing::tiago_model();
  const Chain chain = model.chain(GetParam().root, GetParam().tip);
  const KDL::Chain kdl_chain = bench::make_kdl_chain(model, GetParam().root, GetParam().tip);
  ASSERT_EQ(static_cast<int>(kdl_chain.getNrOfJoints()), chain.dof());
  KDL::ChainFkSolverPos_recursive kdl_fk(kdl_chain);
  KDL::ChainJntToJacSolver kdl_jac(kdl_chain);

  std::mt19937_64 rng(42);
  for (int trial = 0; trial < 1000; ++trial) {
    const JointVector q = testing::random_configuration(chain, rng);
    KDL::JntArray q_kdl(static_cast<unsigned>(chain.dof()));
    for (int i = 0; i < chain.dof(); ++i) q_kdl(static_cast<unsigned>(i)) = q[i];

    Pose X;
    Jacobian J;
    chain.forward_and_jacobian(q, X, J);
    KDL::Frame X_kdl;
    ASSERT_GE(kdl_fk.JntToCart(q_kdl, X_kdl), 0);
    KDL::Jacobian J_kdl(static_cast<unsigned>(chain.dof()));
    ASSERT_GE(kdl_jac.JntToJac(q_kdl, J_kdl), 0);

    for (int r = 0; r < 3; ++r) {
      EXPECT_NEAR(X.translation()[r], X_kdl.p(r), 1e-9);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(X.linear()(r, c), X_kdl.M(r, c), 1e-9);
    }
    // KDL's Jacobian is the tip-origin twist in the root frame, rows (v, ω): same as ours.
    for (int r = 0; r < 6; ++r) {
      for (int c = 0; c < chain.dof(); ++c) {
        EXPECT_NEAR(J(r, c), J_kdl(static_cast<unsigned>(r), static_cast<unsigned>(c)), 1e-9);
      }
    }
    if (HasFailure()) FAIL() << "first disagreement at trial " << trial;
  }
}

INSTANTIATE_TEST_SUITE_P(NamedChains, KdlAgreementTest, ::testing::ValuesIn(kNamedChains),
                         [](const auto& test) { return std::string(test.param.name); });

}  // namespace
}  // namespace bodyfollow::kinematics
