// TorsoProgress: what a person sees of the torso under a coupled raise or lowering
// (participant_body.cpp, lift_push and gaze_tilt).
#include <gtest/gtest.h>

#include "bodyfollow/eval/torso_progress.hpp"

namespace bodyfollow::eval {
namespace {

constexpr double kSeen = 0.005;

TEST(TorsoProgress, ARiseIsSeenOnlyInStepsOfWhatCanBeSeen) {
  TorsoProgress rise;
  rise.begin(0.10, 1.0, +1.0);
  EXPECT_FALSE(rise.moved());
  rise.observe(0.104, 2.0, kSeen);  // 4 mm: not seen
  EXPECT_FALSE(rise.moved());
  EXPECT_DOUBLE_EQ(rise.still_for(2.0), 1.0);
  rise.observe(0.106, 2.5, kSeen);  // 6 mm above the start: seen
  EXPECT_TRUE(rise.moved());
  EXPECT_DOUBLE_EQ(rise.still_for(3.0), 0.5);
  rise.observe(0.090, 4.0, kSeen);  // sinking back is no progress
  EXPECT_DOUBLE_EQ(rise.still_for(4.0), 1.5);
}

TEST(TorsoProgress, ALoweringCountsOnlyDownward) {
  TorsoProgress sink;
  sink.begin(0.30, 0.0, -1.0);
  sink.observe(0.32, 1.0, kSeen);  // rising under a gaze tilt: not what the person asked for
  EXPECT_FALSE(sink.moved());
  EXPECT_DOUBLE_EQ(sink.still_for(3.5), 3.5);
  sink.observe(0.29, 3.5, kSeen);
  EXPECT_TRUE(sink.moved());
  EXPECT_DOUBLE_EQ(sink.still_for(3.5), 0.0);
}

TEST(TorsoProgress, BeginningAgainForgetsTheLastMotion) {
  TorsoProgress p;
  p.begin(0.10, 0.0, +1.0);
  p.observe(0.20, 1.0, kSeen);
  ASSERT_TRUE(p.moved());
  p.begin(0.20, 5.0, +1.0);
  EXPECT_FALSE(p.moved());
  EXPECT_DOUBLE_EQ(p.still_for(6.0), 1.0);
}

TEST(TorsoProgress, NotJudgingYetRestartsTheStillClockButKeepsWhatWasSeen) {
  TorsoProgress p;
  p.begin(0.10, 0.0, +1.0);
  p.not_judged_before(2.0);  // the person's hand is still on its way until 2 s
  EXPECT_DOUBLE_EQ(p.still_for(3.0), 1.0);
  p.observe(0.12, 3.0, kSeen);
  ASSERT_TRUE(p.moved());
  p.not_judged_before(2.5);  // an earlier time moves nothing back
  EXPECT_DOUBLE_EQ(p.still_for(4.0), 1.0);
  p.not_judged_before(3.5);
  EXPECT_TRUE(p.moved());  // the rise seen is not forgotten
  EXPECT_DOUBLE_EQ(p.still_for(4.0), 0.5);
}

}  // namespace
}  // namespace bodyfollow::eval
