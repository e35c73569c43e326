// Tracking's look-ahead on the target stream and its soft limit margins (docs/ik.md).
#include <gtest/gtest.h>

#include <cmath>

#include "bodyfollow/kinematics/ik_solver.hpp"
#include "bodyfollow/kinematics/ik_target_history.hpp"
#include "bodyfollow/kinematics/named_chains.hpp"
#include "ik_test_helpers.hpp"
#include "test_model.hpp"

namespace bodyfollow::kinematics {
namespace {

constexpr double kDt = 0.01;  // 100 Hz

using testing::comfortable;
using testing::expect_within_limits_and_speed;
using testing::fk;
using testing::iterations;

TEST(IkTargetHistory, ExtrapolatesTheLastStepsVelocity) {
  IkTargetHistory history;
  Pose X0 = Pose::Identity();
  Pose X1 = Pose::Identity();
  X1.translation() = Eigen::Vector3d(0.01, -0.02, 0.005);
  X1.linear() = Eigen::AngleAxisd(0.03, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  JointVector q(7);
  q.setZero();
  Pose X_predicted;
  EXPECT_FALSE(history.predict(X1, 10.0, X_predicted));  // nothing recorded yet
  history.record(X0, q, kDt);
  EXPECT_TRUE(history.continues(q, kDt));
  EXPECT_FALSE(history.continues(q, 2.0 * kDt));
  JointVector other = q;
  other[2] = 1e-9;
  EXPECT_FALSE(history.continues(other, kDt));
  ASSERT_TRUE(history.predict(X1, 10.0, X_predicted));
  EXPECT_NEAR((X_predicted.translation() - Eigen::Vector3d(0.11, -0.22, 0.055)).norm(), 0.0, 1e-12);
  const Eigen::AngleAxisd turn(X_predicted.linear());
  EXPECT_NEAR(turn.angle(), 0.33, 1e-12);
  EXPECT_NEAR(turn.axis().z(), 1.0, 1e-12);
  // A target that did not move predicts nothing.
  EXPECT_FALSE(history.predict(X0, 10.0, X_predicted));
}

// With redundancy a target near a limit can usually be reached outside the margin; the elbow's
// angle, though, is fixed by the shoulder–wrist distance. A target that needs the elbow
// inside its margin: soft margins (the default) reach it, never past the limit; hard margins
// (margin_yield 0, the behaviour before) stop at the margin and never solve it.
TEST(IkTrack, SoftMarginsReachATargetOnlyReachableInsideTheMargin) {
  const Chain chain = named_chain(testing::tiago_model(), "right_arm");
  const JointLimits& elbow = chain.limits()[3];
  JointVector q_goal = comfortable(chain);
  q_goal[3] = elbow.upper - 0.03;
  const Pose X_RG = fk(chain, q_goal);
  for (const double yield : {1.0, 0.0}) {
    IkConfig config;
    config.teleop.margin_yield = yield;
    IkSolver solver(chain, config);
    JointVector q = comfortable(chain);
    int solved = 0;
    for (int step = 0; step < 300; ++step) {
      const IkResult r = solver.track(X_RG, q, kDt, iterations(60));
      expect_within_limits_and_speed(chain, q, r.q, kDt, step);
      solved += r.solved() ? 1 : 0;
      q = r.q;
    }
    if (yield > 0.0) {
      EXPECT_GT(solved, 200) << "soft margins";
      EXPECT_GT(q[3], elbow.upper - config.teleop.limit_margin);
    } else {
      EXPECT_EQ(solved, 0) << "hard margins";
      EXPECT_LE(q[3], elbow.upper - config.teleop.limit_margin + 1e-12);
    }
  }
}

// A target reachable outside the margins is reached there: the margins stay soft only for
// targets that need them.
TEST(IkTrack, SoftMarginsAreEnteredOnlyWhenNeeded) {
  const Chain chain = named_chain(testing::tiago_model(), "right_arm");
  const IkConfig config;
  IkSolver solver(chain, config);
  JointVector q = comfortable(chain);
  JointVector q_goal = q;
  q_goal[0] += 0.3;
  q_goal[4] -= 0.4;
  const Pose X_RG = fk(chain, q_goal);
  for (int step = 0; step < 300; ++step) q = solver.track(X_RG, q, kDt, iterations(60)).q;
  for (int i = 0; i < chain.dof(); ++i) {
    const JointLimits& l = chain.limits()[static_cast<std::size_t>(i)];
    EXPECT_GE(q[i], l.lower + config.teleop.limit_margin) << "joint " << i;
    EXPECT_LE(q[i], l.upper - config.teleop.limit_margin) << "joint " << i;
  }
}

// The look-ahead reads only the stream's own past: a call that does not continue the stream
// (other joints than the last step returned) gives what a fresh solver gives.
TEST(IkTrack, ACallOutsideTheStreamIsNotSteeredByItsHistory) {
  const Chain chain = named_chain(testing::tiago_model(), "right_arm");
  IkSolver streaming(chain);
  JointVector q = comfortable(chain);
  Pose X_RG = fk(chain, q);
  for (int step = 0; step < 50; ++step) {
    X_RG.translation() += Eigen::Vector3d(0.002, -0.001, 0.001);
    q = streaming.track(X_RG, q, kDt, iterations(60)).q;
  }
  X_RG.translation() += Eigen::Vector3d(0.002, -0.001, 0.001);
  JointVector elsewhere = q;
  elsewhere[6] += 0.01;
  IkSolver fresh(chain);
  const IkResult a = streaming.track(X_RG, elsewhere, kDt, iterations(60));
  const IkResult b = fresh.track(X_RG, elsewhere, kDt, iterations(60));
  EXPECT_EQ(a.status, b.status);
  for (int i = 0; i < chain.dof(); ++i) EXPECT_EQ(a.q[i], b.q[i]) << "joint " << i;
}

// The same stream gives bitwise the same joints on two solvers, look-ahead included (the
// stream moves: most of its steps are solved, so the look-ahead runs).
TEST(IkTrack, LookAheadIsDeterministicOnAStream) {
  const Chain chain = named_chain(testing::tiago_model(), "right_body");
  IkSolver a(chain);
  IkSolver b(chain);
  JointVector q_path = chain.mid_range();
  q_path[4] = 1.0;
  JointVector qa = q_path;
  JointVector qb = q_path;
  int solved = 0;
  for (int step = 0; step < 400; ++step) {
    const double t = step * kDt;
    JointVector q_next = q_path;
    // torso_lift_joint (metres) a little, every arm joint 0.2 rad, at 0.14 rad/s at most.
    for (int i = 0; i < chain.dof(); ++i)
      q_next[i] += (i == 0 ? 0.03 : 0.2) * std::sin(0.7 * t + i);
    const Pose X_RG = fk(chain, q_next);
    const IkResult ra = a.track(X_RG, qa, kDt, iterations(60));
    const IkResult rb = b.track(X_RG, qb, kDt, iterations(60));
    ASSERT_EQ(ra.status, rb.status) << "step " << step;
    for (int i = 0; i < chain.dof(); ++i) ASSERT_EQ(ra.q[i], rb.q[i]) << "step " << step;
    expect_within_limits_and_speed(chain, qa, ra.q, kDt, step);
    solved += ra.solved() ? 1 : 0;
    qa = ra.q;
    qb = rb.q;
  }
  EXPECT_GT(solved, 300);
}

}  // namespace
}  // namespace bodyfollow::kinematics
