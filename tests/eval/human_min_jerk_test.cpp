// Minimum-jerk movement: boundary conditions, the bell velocity profile, slerp orientation.
#include "bodyfollow/eval/human_min_jerk.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace bodyfollow::eval {
namespace {

TEST(HumanMinJerk, TimeLawHasRestAtBothEnds) {
  EXPECT_DOUBLE_EQ(min_jerk_s(0.0), 0.0);
  EXPECT_DOUBLE_EQ(min_jerk_s(1.0), 1.0);
  EXPECT_DOUBLE_EQ(min_jerk_ds(0.0), 0.0);
  EXPECT_DOUBLE_EQ(min_jerk_ds(1.0), 0.0);
  EXPECT_DOUBLE_EQ(min_jerk_dds(0.0), 0.0);
  EXPECT_DOUBLE_EQ(min_jerk_dds(1.0), 0.0);
  EXPECT_DOUBLE_EQ(min_jerk_s(0.5), 0.5);
  // Clamped outside [0, 1].
  EXPECT_DOUBLE_EQ(min_jerk_s(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(min_jerk_s(2.0), 1.0);
}

TEST(HumanMinJerk, TimeOfAShareInvertsTheTimeLaw) {
  // Inside, the time itself comes back; at the ends the law is flat, so only the share does.
  for (const double tau : {0.05, 0.2, 0.5, 0.77, 0.95}) {
    EXPECT_NEAR(min_jerk_tau(min_jerk_s(tau)), tau, 1e-8) << tau;
  }
  for (const double s : {0.0, 1e-6, 0.3, 0.999999, 1.0}) {
    EXPECT_NEAR(min_jerk_s(min_jerk_tau(s)), s, 1e-8) << s;
  }
  EXPECT_DOUBLE_EQ(min_jerk_tau(-0.5), min_jerk_tau(0.0));
  EXPECT_DOUBLE_EQ(min_jerk_tau(2.0), min_jerk_tau(1.0));
}

TEST(HumanMinJerk, DerivativesMatchFiniteDifferences) {
  const double h = 1e-6;
  for (double tau = 0.05; tau < 1.0; tau += 0.1) {
    EXPECT_NEAR(min_jerk_ds(tau), (min_jerk_s(tau + h) - min_jerk_s(tau - h)) / (2 * h), 1e-6);
    EXPECT_NEAR(min_jerk_dds(tau), (min_jerk_ds(tau + h) - min_jerk_ds(tau - h)) / (2 * h), 1e-5);
  }
}

TEST(HumanMinJerk, Vec3StartsAndEndsAtRestAndPeaksAtHalfTime) {
  const MinJerkVec3 move{{0.1, 0.2, 0.3}, {0.5, -0.1, 0.6}, 2.0, 0.8};
  const double distance = norm(sub(move.end, move.start));
  EXPECT_EQ(move.position(2.0), move.start);
  EXPECT_EQ(move.position(1.0), move.start);
  EXPECT_NEAR(norm(sub(move.position(2.8), move.end)), 0.0, 1e-15);
  EXPECT_EQ(move.position(5.0), move.end);
  EXPECT_DOUBLE_EQ(norm(move.velocity(2.0)), 0.0);
  EXPECT_DOUBLE_EQ(norm(move.velocity(2.8)), 0.0);
  EXPECT_DOUBLE_EQ(norm(move.acceleration(2.0)), 0.0);
  EXPECT_DOUBLE_EQ(norm(move.acceleration(2.8)), 0.0);
  // Speed sampled over the movement: the peak is at T/2 and equals 1.875 D / T.
  double peak = 0.0, peak_time = 0.0;
  for (int i = 1; i < 800; ++i) {
    const double t = 2.0 + 0.8 * i / 800.0;
    const double speed = norm(move.velocity(t));
    if (speed > peak) {
      peak = speed;
      peak_time = t;
    }
  }
  EXPECT_NEAR(peak, 1.875 * distance / 0.8, 1e-9);
  EXPECT_NEAR(peak_time, 2.4, 1e-9);
  // The bell is symmetric about T/2.
  EXPECT_NEAR(norm(move.velocity(2.1)), norm(move.velocity(2.7)), 1e-12);
  // A straight line: the midpoint is the mean of the ends.
  const core::Vec3 mid = move.position(2.4);
  EXPECT_NEAR(mid.x, 0.3, 1e-12);
  EXPECT_NEAR(mid.y, 0.05, 1e-12);
}

TEST(HumanMinJerk, QuatFollowsTheTimeLawAlongTheShortArc) {
  const double angle = 1.2;
  const core::Quat end{std::cos(angle / 2), 0.0, 0.0, std::sin(angle / 2)};
  const MinJerkQuat turn{{}, end, 0.0, 1.0};
  EXPECT_NEAR(angle_between(turn.orientation(0.0), turn.start), 0.0, 1e-7);
  EXPECT_NEAR(angle_between(turn.orientation(1.0), end), 0.0, 1e-7);
  for (double t = 0.1; t < 1.0; t += 0.2) {
    EXPECT_NEAR(angle_between(turn.orientation(t), turn.start), angle * min_jerk_s(t), 1e-7);
  }
  EXPECT_NEAR(turn.angular_speed(0.5), 1.875 * angle, 1e-12);
  EXPECT_DOUBLE_EQ(turn.angular_speed(0.0), 0.0);
  // The same end written with the opposite sign is the same rotation: still the short arc.
  const MinJerkQuat flipped{{}, {-end.w, -end.x, -end.y, -end.z}, 0.0, 1.0};
  EXPECT_NEAR(angle_between(flipped.orientation(0.5), turn.start), angle * 0.5, 1e-7);
}

}  // namespace
}  // namespace bodyfollow::eval
