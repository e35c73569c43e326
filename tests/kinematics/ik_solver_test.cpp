// One-shot IK: FK(IK(x)) = x on seeded random reachable poses, limits always respected,
// bitwise reproducible, and the solve types choose what they promise.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <thread>
#include <vector>

#include "bodyfollow/kinematics/ik_solver.hpp"
#include "bodyfollow/kinematics/named_chains.hpp"
#include "ik_test_helpers.hpp"
#include "test_model.hpp"

namespace bodyfollow::kinematics {
namespace {

using testing::fk;
using testing::iterations;

bool bitwise_equal(const JointVector& a, const JointVector& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

struct ChainAndStrategy {
  const char* chain;
  IkStrategy strategy;
};

class IkSolveTest : public ::testing::TestWithParam<ChainAndStrategy> {};

TEST_P(IkSolveTest, ReachesSeededRandomPosesWithinToleranceAndLimits) {
  const Chain chain = named_chain(testing::tiago_model(), GetParam().chain);
  IkConfig config;
  config.strategy = GetParam().strategy;
  IkSolver solver(chain, config);
  std::mt19937_64 rng(11);
  constexpr int kPoses = 40;
  int solved = 0;
  for (int trial = 0; trial < kPoses; ++trial) {
    const Pose X_RG = fk(chain, testing::random_configuration(chain, rng));
    const IkResult r = solver.solve(X_RG, chain.mid_range(), iterations(20000));
    ASSERT_TRUE(chain.within_limits(r.q)) << "trial " << trial;
    const PoseError e = pose_error(X_RG, fk(chain, r.q));
    EXPECT_NEAR(e.position_norm(), r.position_error, 1e-12);
    EXPECT_NEAR(e.orientation_norm(), r.orientation_error, 1e-12);
    if (r.solved()) {
      ++solved;
      EXPECT_LE(e.position_norm(), config.tolerance) << "trial " << trial;
      EXPECT_LE(e.orientation_norm(), config.tolerance) << "trial " << trial;
    } else {
      EXPECT_EQ(r.status, IkStatus::not_found);
      EXPECT_GT(e.position_norm() + e.orientation_norm(), config.tolerance);
    }
    EXPECT_LE(r.iterations, 20000);
  }
  // Every pose is reachable (it came from FK); the search should miss almost none.
  EXPECT_GE(solved, kPoses - 1);
}

INSTANTIATE_TEST_SUITE_P(
    Chains, IkSolveTest,
    ::testing::Values(ChainAndStrategy{"right_arm", IkStrategy::interleaved},
                      ChainAndStrategy{"left_grasp", IkStrategy::interleaved},
                      ChainAndStrategy{"right_body", IkStrategy::interleaved},
                      ChainAndStrategy{"left_arm", IkStrategy::dls_only},
                      ChainAndStrategy{"right_grasp", IkStrategy::slsqp_only}),
    [](const auto& test) {
      return std::string(test.param.chain) + "_" +
             std::string(kIkStrategyNames[static_cast<std::size_t>(test.param.strategy)]);
    });

TEST(IkSolve, SameInputsAndSeedGiveBitwiseIdenticalResults) {
  const Chain chain = named_chain(testing::tiago_model(), "right_arm");
  IkSolver first(chain);
  IkSolver second(chain);
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 12; ++trial) {
    const Pose X_RG = fk(chain, testing::random_configuration(chain, rng));
    const JointVector seed = testing::random_configuration(chain, rng);
    const IkResult a = first.solve(X_RG, seed, iterations(2000));
    const IkResult again = first.solve(X_RG, seed, iterations(2000));  // history-free
    const IkResult b = second.solve(X_RG, seed, iterations(2000));
    EXPECT_TRUE(bitwise_equal(a.q, again.q)) << "trial " << trial;
    EXPECT_TRUE(bitwise_equal(a.q, b.q)) << "trial " << trial;
    EXPECT_EQ(a.iterations, b.iterations);
    EXPECT_EQ(a.attempts, b.attempts);
    EXPECT_EQ(a.status, b.status);
  }
}

TEST(IkSolve, SolversOnTwoThreadsGiveWhatOneThreadGives) {
  // One solver per arm, each on its own thread: nothing is shared between instances.
  const Chain right = named_chain(testing::tiago_model(), "right_arm");
  const Chain left = named_chain(testing::tiago_model(), "left_arm");
  std::mt19937_64 rng(9);
  std::vector<Pose> right_targets, left_targets;
  for (int i = 0; i < 10; ++i) {
    right_targets.push_back(fk(right, testing::random_configuration(right, rng)));
    left_targets.push_back(fk(left, testing::random_configuration(left, rng)));
  }
  const auto solve_all = [](const Chain& chain, const std::vector<Pose>& targets) {
    IkSolver solver(chain);
    std::vector<JointVector> out;
    for (const Pose& X : targets)
      out.push_back(solver.solve(X, chain.mid_range(), iterations(2000)).q);
    return out;
  };
  const std::vector<JointVector> right_alone = solve_all(right, right_targets);
  const std::vector<JointVector> left_alone = solve_all(left, left_targets);
  std::vector<JointVector> right_threaded, left_threaded;
  std::thread a([&] { right_threaded = solve_all(right, right_targets); });
  std::thread b([&] { left_threaded = solve_all(left, left_targets); });
  a.join();
  b.join();
  for (std::size_t i = 0; i < right_targets.size(); ++i) {
    EXPECT_TRUE(bitwise_equal(right_alone[i], right_threaded[i])) << i;
    EXPECT_TRUE(bitwise_equal(left_alone[i], left_threaded[i])) << i;
  }
}

TEST(IkSolve, DistanceAndManipulabilityPickTheBestOfWhatSpeedWouldFindFirst) {
  const Chain chain = named_chain(testing::tiago_model(), "right_arm");
  IkConfig speed_config;
  IkConfig distance_config;
  distance_config.solve_type = IkSolveType::distance;
  IkConfig manipulability_config;
  manipulability_config.solve_type = IkSolveType::manipulability;
  IkSolver speed(chain, speed_config);
  IkSolver distance(chain, distance_config);
  IkSolver manip(chain, manipulability_config);
  std::mt19937_64 rng(8);
  const auto ratio = [&](const JointVector& q) {
    Pose X;
    Jacobian J;
    chain.forward_and_jacobian(q, X, J);
    const Manipulability m = manipulability(J);
    return m.sigma_min / m.sigma_max;
  };
  int compared = 0;
  for (int trial = 0; trial < 5; ++trial) {
    const Pose X_RG = fk(chain, testing::random_configuration(chain, rng));
    const JointVector seed = testing::random_configuration(chain, rng);
    const IkResult s = speed.solve(X_RG, seed, iterations(500));
    if (!s.solved()) continue;
    ++compared;
    const IkResult d = distance.solve(X_RG, seed, iterations(500));
    const IkResult m = manip.solve(X_RG, seed, iterations(500));
    ASSERT_TRUE(d.solved());
    ASSERT_TRUE(m.solved());
    // Both search the whole budget; their first solution is speed's (same restarts).
    EXPECT_EQ(d.iterations, 500);
    EXPECT_LE((d.q - seed).norm(), (s.q - seed).norm() + 1e-12);
    EXPECT_GE(ratio(m.q), ratio(s.q) - 1e-12);
  }
  EXPECT_GE(compared, 4);
}

TEST(IkSolve, UnreachableTargetGivesTheClosestFoundWithinLimits) {
  const Chain chain = named_chain(testing::tiago_model(), "right_arm");
  IkSolver solver(chain);
  Pose X_RG = Pose::Identity();
  X_RG.translation() = Eigen::Vector3d(2.0, -1.0, 0.5);  // far beyond the arm's reach
  const IkResult r = solver.solve(X_RG, chain.mid_range(), iterations(1000));
  EXPECT_EQ(r.status, IkStatus::not_found);
  EXPECT_TRUE(chain.within_limits(r.q));
  EXPECT_EQ(r.iterations, 1000);
  // The closest found points the arm at the target: much nearer than the mid-range pose.
  const double mid_error = (X_RG.translation() - fk(chain, chain.mid_range()).translation()).norm();
  EXPECT_LT(r.position_error, mid_error - 0.1);
}

TEST(IkSolve, SeedOutsideLimitsIsProjectedAndInvalidInputIsReported) {
  const Chain chain = named_chain(testing::tiago_model(), "right_arm");
  IkSolver solver(chain);
  std::mt19937_64 rng(2);
  const Pose X_RG = fk(chain, testing::random_configuration(chain, rng));
  JointVector seed = chain.mid_range();
  seed[0] = 10.0;
  const IkResult r = solver.solve(X_RG, seed, iterations(20000));
  EXPECT_TRUE(r.solved());
  EXPECT_TRUE(chain.within_limits(r.q));

  Pose bad = X_RG;
  bad.translation().x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(solver.solve(bad, chain.mid_range(), iterations(100)).status, IkStatus::invalid_input);
  EXPECT_EQ(solver.solve(X_RG, JointVector::Zero(3), iterations(100)).status,
            IkStatus::invalid_input);
  EXPECT_EQ(solver.solve(X_RG, chain.mid_range(), iterations(0)).status, IkStatus::not_found);
}

TEST(IkSolve, AFakeClockStopsTheSearchAtItsTimeout) {
  // The clock is the caller's: a counter standing in for time makes the cut-off exact.
  const Chain chain = named_chain(testing::tiago_model(), "right_arm");
  IkSolver solver(chain);
  Pose X_RG = Pose::Identity();
  X_RG.translation() = Eigen::Vector3d(2.0, 0.0, 0.0);  // unreachable: runs to the timeout
  int reads = 0;
  // Each read advances a quarter "second" (exact in binary); the timeout is 25 of them.
  const IkClock clock{[](void* context) { return 0.25 * ++*static_cast<int*>(context); }, &reads};
  const IkResult r = solver.solve(X_RG, chain.mid_range(), IkBudget{1000000, 25.0, clock});
  EXPECT_EQ(r.status, IkStatus::not_found);
  // One read at the start, then one every kClockStride iterations: the 101st read is the
  // first at 25 past the start, taken before iteration 99 * kClockStride + 1.
  EXPECT_EQ(reads, 101);
  EXPECT_EQ(r.iterations, 99 * IkBudgetTracker::kClockStride);
}

TEST(IkSolve, RejectsAnInvalidConfigurationListingEveryProblem) {
  IkConfig config;
  config.tolerance = -1.0;
  config.teleop.velocity_scale = 2.0;
  try {
    IkSolver solver(named_chain(testing::tiago_model(), "right_arm"), config);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ik.tolerance"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("ik.teleop.velocity_scale"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace bodyfollow::kinematics
