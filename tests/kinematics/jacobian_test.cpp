// The geometric Jacobian equals central finite differences of FK, on every named chain.
#include <gtest/gtest.h>

#include "bodyfollow/kinematics/named_chains.hpp"
#include "test_model.hpp"

namespace bodyfollow::kinematics {
namespace {

// Twist (v, ω) that moves X_a to X_b over unit time, to first order.
Eigen::Matrix<double, 6, 1> finite_twist(const Pose& X_a, const Pose& X_b, double h) {
  Eigen::Matrix<double, 6, 1> twist;
  twist.head<3>() = (X_b.translation() - X_a.translation()) / h;
  const Eigen::AngleAxisd dR(X_b.linear() * X_a.linear().transpose());
  twist.tail<3>() = dR.axis() * dR.angle() / h;
  return twist;
}

class JacobianTest : public ::testing::TestWithParam<ChainSpec> {};

TEST_P(JacobianTest, EqualsCentralFiniteDifferencesOn1000SeededConfigurations) {
  const Chain chain = testing::tiago_model().chain(GetParam().root, GetParam().tip);
  std::mt19937_64 rng(20261213);
  constexpr double h = 1e-6;
  double worst = 0.0;
  for (int trial = 0; trial < 1000; ++trial) {
    const JointVector q = testing::random_configuration(chain, rng);
    Pose X;
    Jacobian J;
    chain.forward_and_jacobian(q, X, J);
    for (int i = 0; i < chain.dof(); ++i) {
      JointVector q_plus = q, q_minus = q;
      q_plus[i] += h;
      q_minus[i] -= h;
      Pose X_plus, X_minus;
      chain.forward(q_plus, X_plus);
      chain.forward(q_minus, X_minus);
      const Eigen::Matrix<double, 6, 1> numeric = finite_twist(X_minus, X_plus, 2 * h);
      worst = std::max(worst, (J.col(i) - numeric).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LT(worst, 1e-6) << "worst column difference on " << GetParam().name;
}

TEST_P(JacobianTest, ForwardAndJacobianAgreesWithForward) {
  const Chain chain = testing::tiago_model().chain(GetParam().root, GetParam().tip);
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 100; ++trial) {
    const JointVector q = testing::random_configuration(chain, rng);
    Pose X_a, X_b;
    Jacobian J;
    chain.forward(q, X_a);
    chain.forward_and_jacobian(q, X_b, J);
    EXPECT_TRUE(X_a.isApprox(X_b, 1e-14));
  }
}

INSTANTIATE_TEST_SUITE_P(NamedChains, JacobianTest, ::testing::ValuesIn(kNamedChains),
                         [](const auto& test) { return std::string(test.param.name); });

TEST(Manipulability, MatchesTheSingularValueDecomposition) {
  const Chain chain = named_chain(testing::tiago_model(), "right_arm");
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 100; ++trial) {
    Pose X;
    Jacobian J;
    chain.forward_and_jacobian(testing::random_configuration(chain, rng), X, J);
    const Eigen::MatrixXd J_dynamic = J;
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J_dynamic);
    const auto& s = svd.singularValues();
    const Manipulability m = manipulability(J);
    EXPECT_NEAR(m.sigma_max, s[0], 1e-9);
    EXPECT_NEAR(m.sigma_min, s[5], 1e-7);
    EXPECT_NEAR(m.condition, s[0] / s[5], 1e-6 * s[0] / s[5]);
    EXPECT_NEAR(m.yoshikawa, std::sqrt((J * J.transpose()).determinant()), 1e-9);
  }
}

TEST(Manipulability, SingularAtTheStretchedZeroPose) {
  // At q = 0 the arm is straight out sideways: a classic elbow singularity.
  const Chain chain = named_chain(testing::tiago_model(), "right_arm");
  Pose X;
  Jacobian J;
  chain.forward_and_jacobian(JointVector::Zero(7), X, J);
  EXPECT_GT(manipulability(J).condition, 1e6);
}

}  // namespace
}  // namespace bodyfollow::kinematics
