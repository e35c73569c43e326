// Tracking steps: follow a moving target without jumps, never past a limit or its margin,
// no joint faster than its velocity limit, honest statuses for targets out of reach.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "bodyfollow/kinematics/ik_solver.hpp"
#include "bodyfollow/kinematics/named_chains.hpp"
#include "ik_test_helpers.hpp"
#include "test_model.hpp"

namespace bodyfollow::kinematics {
namespace {

constexpr double kDt = 0.01;  // 100 Hz

using testing::comfortable;
using testing::fk;
using testing::iterations;

// Every joint moved at most its velocity limit × dt (plus rounding) and stayed in limits.
void expect_safe_step(const Chain& chain, const IkConfig& config, const JointVector& from,
                      const JointVector& to, int step) {
  ASSERT_TRUE(chain.within_limits(to)) << "step " << step;
  for (int i = 0; i < chain.dof(); ++i) {
    const JointLimits& l = chain.limits()[static_cast<std::size_t>(i)];
    const double max_step = l.velocity * config.teleop.velocity_scale * kDt;
    EXPECT_LE(std::abs(to[i] - from[i]), max_step * (1 + 1e-12) + 1e-15)
        << "joint " << i << " at step " << step;
    // Inside the margin, or (having started inside it) not moving further out.
    const bool prismatic =
        chain.segments()[static_cast<std::size_t>(i)].type == JointType::prismatic;
    const double margin =
        prismatic ? config.teleop.prismatic_limit_margin : config.teleop.limit_margin;
    const double lo = l.lower + margin;
    const double hi = l.upper - margin;
    EXPECT_TRUE(to[i] >= lo || to[i] >= from[i]) << "joint " << i << " at step " << step;
    EXPECT_TRUE(to[i] <= hi || to[i] <= from[i]) << "joint " << i << " at step " << step;
  }
}

TEST(IkTrack, FollowsASmoothTargetPathSolvingEveryStep) {
  const Chain chain = named_chain(testing::tiago_model(), "right_arm");
  const IkConfig config;
  IkSolver solver(chain, config);
  const JointVector q0 = comfortable(chain);
  // The target comes from a smooth joint path, so it is reachable at every step.
  const auto path = [&](int step) {
    JointVector q_path = q0;
    const double t = step * kDt;
    for (int i = 0; i < chain.dof(); ++i) q_path[i] += 0.4 * std::sin(0.5 * t + i);
    return q_path;
  };
  JointVector q = path(0);
  for (int step = 1; step <= 400; ++step) {
    const JointVector q_path = path(step);
    const IkResult r = solver.track(fk(chain, q_path), q, kDt, iterations(60));
    ASSERT_EQ(r.status, IkStatus::solved) << "step " << step;
    expect_safe_step(chain, config, q, r.q, step);
    EXPECT_LE(r.position_error, config.tolerance);
    EXPECT_LE(r.orientation_error, config.tolerance);
    EXPECT_LE(r.iterations, 10);  // a few Gauss–Newton steps from the previous solution
    q = r.q;
  }
}

TEST(IkTrack, UnreachableTargetGivesTheClosestConfigurationWithoutAJump) {
  for (const char* name : {"right_arm", "left_body"}) {
    const Chain chain = named_chain(testing::tiago_model(), name);
    const IkConfig config;
    IkSolver solver(chain, config);
    JointVector q = chain.mid_range();
    Pose X_RG = fk(chain, q);
    X_RG.translation() += Eigen::Vector3d(0.3, -1.0, 0.3);  // beyond reach
    IkStatus last = IkStatus::solved;
    int step_limited = 0;
    for (int step = 1; step <= 600; ++step) {
      const IkResult r = solver.track(X_RG, q, kDt, iterations(60));
      ASSERT_NE(r.status, IkStatus::solved) << name << " step " << step;
      ASSERT_NE(r.status, IkStatus::jump_rejected) << name << " step " << step;
      expect_safe_step(chain, config, q, r.q, step);
      if (r.status == IkStatus::step_limited) ++step_limited;
      last = r.status;
      q = r.q;
    }
    EXPECT_GT(step_limited, 10) << name;  // first it moves at full speed toward the target
    EXPECT_EQ(last, IkStatus::unreachable) << name;  // then settles where it is closest

    // Settled: a further step does not move, and nothing nearby inside the box is closer
    // (to the solver's stopping rule: less than 1e-4 of the squared error to gain).
    const IkResult settled = solver.track(X_RG, q, kDt, iterations(60));
    EXPECT_LT((settled.q - q).norm(), 1e-6) << name;
    const double w = config.orientation_weight;
    const double settled_error = pose_error(X_RG, fk(chain, q)).weighted_squared(w);
    IkBox box;
    ASSERT_TRUE(solver.tracking_box(q, kDt, box));
    for (int i = 0; i < chain.dof(); ++i) {
      for (const double delta : {-1e-3, 1e-3}) {
        JointVector probe = q;
        probe[i] += delta;
        box.project(probe);
        EXPECT_GE(pose_error(X_RG, fk(chain, probe)).weighted_squared(w),
                  settled_error * (1 - 1e-4))
            << name << " joint " << i;
      }
    }
  }
}

TEST(IkTrack, ATargetJumpIsApproachedAtTheVelocityLimitThenSolved) {
  const Chain chain = named_chain(testing::tiago_model(), "left_arm");
  const IkConfig config;
  IkSolver solver(chain, config);
  JointVector q = comfortable(chain);
  JointVector q_goal = q;
  q_goal[0] += 0.3;  // reachable, but 0.3 rad of shoulder away: many steps at 100 Hz
  q_goal[4] -= 0.4;
  const Pose X_RG = fk(chain, q_goal);
  int steps = 0;
  IkResult r;
  do {
    r = solver.track(X_RG, q, kDt, iterations(60));
    ASSERT_NE(r.status, IkStatus::unreachable) << "step " << steps;
    expect_safe_step(chain, config, q, r.q, steps);
    q = r.q;
  } while (r.status != IkStatus::solved && ++steps < 1000);
  EXPECT_EQ(r.status, IkStatus::solved);
  EXPECT_GE(steps, 10);  // 0.4 rad at 1.95 rad/s is at least 20 steps of 10 ms
}

TEST(IkTrack, AJumpAboveTheConfiguredLimitIsRejectedAndTheJointsHeld) {
  const Chain chain = named_chain(testing::tiago_model(), "right_arm");
  IkConfig config;
  config.teleop.max_joint_jump = 0.001;
  IkSolver solver(chain, config);
  const JointVector q = comfortable(chain);
  JointVector q_goal = q;
  q_goal[2] += 0.05;
  const IkResult r = solver.track(fk(chain, q_goal), q, 0.1, iterations(60));
  EXPECT_EQ(r.status, IkStatus::jump_rejected);
  EXPECT_EQ(std::memcmp(r.q.data(), q.data(), sizeof(double) * 7), 0);
}

TEST(IkTrack, KeepsTheMarginFromJointLimits) {
  const Chain chain = named_chain(testing::tiago_model(), "right_arm");
  const IkConfig config;
  IkSolver solver(chain, config);
  JointVector q = comfortable(chain);
  // A target at the wrist's limit: tracking stops the wrist at the margin instead.
  JointVector q_goal = q;
  const JointLimits& wrist = chain.limits()[5];
  q_goal[5] = wrist.upper - 0.01;
  const Pose X_RG = fk(chain, q_goal);
  for (int step = 0; step < 300; ++step) {
    const IkResult r = solver.track(X_RG, q, kDt, iterations(60));
    expect_safe_step(chain, config, q, r.q, step);
    q = r.q;
  }
  for (int i = 0; i < chain.dof(); ++i) {
    const JointLimits& l = chain.limits()[static_cast<std::size_t>(i)];
    EXPECT_GE(q[i], l.lower + config.teleop.limit_margin - 1e-12) << "joint " << i;
    EXPECT_LE(q[i], l.upper - config.teleop.limit_margin + 1e-12) << "joint " << i;
  }
}

TEST(IkTrack, InvalidInputHoldsTheCurrentJoints) {
  const Chain chain = named_chain(testing::tiago_model(), "right_arm");
  IkSolver solver(chain);
  const JointVector q = comfortable(chain);
  const Pose X_RG = fk(chain, q);
  EXPECT_EQ(solver.track(X_RG, q, 0.0, iterations(60)).status, IkStatus::invalid_input);
  EXPECT_EQ(solver.track(X_RG, q, std::nan(""), iterations(60)).status, IkStatus::invalid_input);
  JointVector far_out = q;
  far_out[3] = chain.limits()[3].upper + 0.5;  // more than one step past its limit
  const IkResult r = solver.track(X_RG, far_out, kDt, iterations(60));
  EXPECT_EQ(r.status, IkStatus::invalid_input);
  EXPECT_EQ(r.q[3], far_out[3]);
  // Just past a limit (sensor noise): brought inside within one step.
  JointVector just_out = q;
  just_out[3] = chain.limits()[3].upper + 0.001;
  const IkResult inside = solver.track(X_RG, just_out, kDt, iterations(60));
  EXPECT_NE(inside.status, IkStatus::invalid_input);
  EXPECT_TRUE(chain.within_limits(inside.q));
}

TEST(IkTrack, SameInputsGiveBitwiseIdenticalSteps) {
  const Chain chain = named_chain(testing::tiago_model(), "right_body");
  IkSolver a(chain);
  IkSolver b(chain);
  JointVector q = chain.mid_range();
  JointVector q_goal = q;
  q_goal.array() += 0.2;
  const Pose X_RG = fk(chain, q_goal);
  JointVector qa = q;
  JointVector qb = q;
  for (int step = 0; step < 50; ++step) {
    const IkResult ra = a.track(X_RG, qa, kDt, iterations(60));
    const IkResult rb = b.track(X_RG, qb, kDt, iterations(60));
    ASSERT_EQ(std::memcmp(ra.q.data(), rb.q.data(), sizeof(double) * 8), 0) << step;
    ASSERT_EQ(ra.status, rb.status);
    qa = ra.q;
    qb = rb.q;
  }
}

}  // namespace
}  // namespace bodyfollow::kinematics
