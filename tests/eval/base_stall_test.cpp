// BaseStall (base_stall.hpp): whether a base follows the drive the safety layer lets through,
// judged over windows of let-through motion.
#include <gtest/gtest.h>

#include "bodyfollow/eval/base_stall.hpp"

namespace bodyfollow::eval {
namespace {

// 10 s of 10 ms ticks with the drive let through at `let` m/s while the base moves along x at
// `moves` m/s; whether the last whole window was a stall.
bool stalled_after(double let, double moves) {
  BaseStall stall(0.02, 0.25);
  stall.begin(0.0, 0.0, 0.0);
  for (int k = 1; k <= 1000; ++k) {
    const double t = 0.01 * k;
    stall.observe(moves * t, 0.0, t, let);
  }
  return stall.stalled();
}

TEST(BaseStall, ABaseThatFollowsTheDriveIsNotStalled) {
  EXPECT_FALSE(stalled_after(0.03, 0.03));
  EXPECT_FALSE(stalled_after(0.01, 0.01));  // damped near furniture, and followed
}

TEST(BaseStall, ABaseThatStaysPutUnderADriveLetThroughIsStalled) {
  EXPECT_TRUE(stalled_after(0.01, 0.0));
  EXPECT_TRUE(stalled_after(0.01, 0.002));  // a fifth of it: the traced creep was 7 %
}

TEST(BaseStall, AQuarterOfTheLetThroughSpeedIsTheBoundary) {
  EXPECT_FALSE(stalled_after(0.02, 0.006));  // 30 %
  EXPECT_TRUE(stalled_after(0.02, 0.004));   // 20 %
}

TEST(BaseStall, NothingLetThroughIsNeverJudged) {
  // A drive the safety layer holds is refused by the share of the asked velocity let
  // through, not by this.
  EXPECT_FALSE(stalled_after(0.0, 0.0));
}

TEST(BaseStall, ANewDriveStartsUnjudged) {
  BaseStall stall(0.02, 0.25);
  stall.begin(0.0, 0.0, 0.0);
  for (int k = 1; k <= 300; ++k) stall.observe(0.0, 0.0, 0.01 * k, 0.03);
  ASSERT_TRUE(stall.stalled());
  stall.begin(0.0, 0.0, 3.0);
  EXPECT_FALSE(stall.stalled());
}

TEST(BaseStall, WatchBeginsWithTheDriveAndForgetsItAfter) {
  BaseStall stall(0.02, 0.25);
  for (int k = 0; k <= 300; ++k) stall.watch(true, 0.0, 0.0, 0.01 * k, 0.03);
  ASSERT_TRUE(stall.stalled());
  stall.watch(false, 0.0, 0.0, 3.01, 0.0);  // no drive: nothing to judge
  EXPECT_FALSE(stall.stalled());
  // The next drive is watched from where it starts, not from where the last one did.
  for (int k = 0; k <= 300; ++k) stall.watch(true, 0.03 * 0.01 * k, 0.0, 4.0 + 0.01 * k, 0.03);
  EXPECT_FALSE(stall.stalled());
}

}  // namespace
}  // namespace bodyfollow::eval
