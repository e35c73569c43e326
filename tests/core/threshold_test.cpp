// Eq. (1): the threshold function Gamma(s; tau, u), and its hysteretic form.
#include "bodyfollow/core/threshold.hpp"

#include <gtest/gtest.h>

namespace bodyfollow::core {
namespace {

TEST(Eq1, AboveThresholdGivesU) {
  EXPECT_EQ(threshold(0.7, 0.5, 2.0), 2.0);
}
TEST(Eq1, BelowMinusThresholdGivesMinusU) {
  EXPECT_EQ(threshold(-0.7, 0.5, 2.0), -2.0);
}
TEST(Eq1, InsideGivesZero) {
  EXPECT_EQ(threshold(0.2, 0.5, 2.0), 0.0);
  EXPECT_EQ(threshold(-0.2, 0.5, 2.0), 0.0);
}
TEST(Eq1, InequalitiesAreStrict) {
  EXPECT_EQ(threshold(0.5, 0.5, 2.0), 0.0);
  EXPECT_EQ(threshold(-0.5, 0.5, 2.0), 0.0);
}
TEST(Eq1, SymmetricFormEqualsTwoSidedFormWithMinusTau) {
  for (double s = -1.0; s <= 1.0; s += 0.125) {
    EXPECT_EQ(threshold(s, 0.5, 3.0), threshold(s, -0.5, 0.5, 3.0)) << s;
  }
}
TEST(Eq1, TwoSidedFormUsesEachSidesThreshold) {
  EXPECT_EQ(threshold(0.4, -0.49, 0.36, 1.0), 1.0);
  EXPECT_EQ(threshold(-0.45, -0.49, 0.36, 1.0), 0.0);
  EXPECT_EQ(threshold(-0.5, -0.49, 0.36, 1.0), -1.0);
}
TEST(Eq1, ZeroHysteresisIsEq1Exactly) {
  ThresholdLatch latch;
  for (double s : {0.0, 0.6, 0.55, 0.5, 0.45, -0.6, -0.5, -0.4, 0.51}) {
    EXPECT_EQ(hysteretic_threshold(s, -0.5, 0.5, 0.0, 1.0, latch), threshold(s, 0.5, 1.0)) << s;
  }
}
TEST(Eq1, HysteresisHoldsUntilBackInsideTheBand) {
  ThresholdLatch latch;
  EXPECT_EQ(hysteretic_threshold(0.45, -0.5, 0.5, 0.1, 1.0, latch), 0.0);  // not yet on
  EXPECT_EQ(hysteretic_threshold(0.51, -0.5, 0.5, 0.1, 1.0, latch), 1.0);  // fires
  EXPECT_EQ(hysteretic_threshold(0.45, -0.5, 0.5, 0.1, 1.0, latch), 1.0);  // held in band
  EXPECT_EQ(hysteretic_threshold(0.40, -0.5, 0.5, 0.1, 1.0, latch), 0.0);  // band edge: off
  EXPECT_EQ(hysteretic_threshold(0.45, -0.5, 0.5, 0.1, 1.0, latch), 0.0);  // stays off
  EXPECT_EQ(hysteretic_threshold(-0.55, -0.5, 0.5, 0.1, 1.0, latch), -1.0);
  EXPECT_EQ(hysteretic_threshold(-0.45, -0.5, 0.5, 0.1, 1.0, latch), -1.0);
}

}  // namespace
}  // namespace bodyfollow::core
