// Properties of the safety layer over random seeded command streams (the fuzz driver's
// generator and invariants, tests/fuzz/safety_fuzz_driver.hpp): no joint target beyond its
// limits minus margin, its velocity limit or per-tick cap; no base velocity toward an
// obstacle inside the stop distance; stale input stops base and torso; all outputs finite.
#include <gtest/gtest.h>

#include "safety_fuzz_driver.hpp"

namespace bodyfollow::fuzz {
namespace {

void expect_clean(const FuzzStats& s, std::uint64_t seed) {
  EXPECT_EQ(s.non_finite, 0u) << seed;
  EXPECT_EQ(s.joint_limit, 0u) << seed;
  EXPECT_EQ(s.joint_step, 0u) << seed;
  EXPECT_EQ(s.held_moved, 0u) << seed;
  EXPECT_EQ(s.base_speed, 0u) << seed;
  EXPECT_EQ(s.base_toward, 0u) << seed;
  EXPECT_EQ(s.stale_moving, 0u) << seed;
  EXPECT_EQ(s.end_effector, 0u) << seed;
}

TEST(SafetyProperties, RandomStreamsKeepEveryInvariant) {
  FuzzStats total;
  for (std::uint64_t seed = 100; seed < 110; ++seed) {
    FuzzStats s;
    SafetyFuzzer fuzzer(seed);
    fuzzer.run(20000, s);
    expect_clean(s, seed);
    total.damped += s.damped;
    total.stopped += s.stopped;
    total.position_clamped += s.position_clamped;
    total.ee_filtered += s.ee_filtered;
  }
  // The streams did reach the rules they check.
  EXPECT_GT(total.damped, 0u);
  EXPECT_GT(total.stopped, 0u);
  EXPECT_GT(total.position_clamped, 0u);
  EXPECT_GT(total.ee_filtered, 0u);
}

// The checker can fail: checked against stricter limits than the layer runs with, each
// invariant reports violations.
FuzzStats checked_against(const SafetyConfig& checker) {
  FuzzStats s;
  SafetyFuzzer fuzzer(7, ControllerConfig{}, SafetyConfig{}, &checker);
  fuzzer.run(20000, s);
  return s;
}

TEST(SafetyProperties, TheCheckerDetectsBaseMotionTowardAnObstacle) {
  SafetyConfig checker;
  checker.base.stop_distance = 0.45;
  EXPECT_GT(checked_against(checker).base_toward, 0u);
}

TEST(SafetyProperties, TheCheckerDetectsJointLimitAndStepViolations) {
  SafetyConfig checker;
  checker.joints.arm_margin[1] = 0.3;
  checker.joints.arm_velocity[2] = 1.0;
  const FuzzStats s = checked_against(checker);
  EXPECT_GT(s.joint_limit, 0u);
  EXPECT_GT(s.joint_step, 0u);
}

TEST(SafetyProperties, TheCheckerDetectsEndEffectorMotionTowardFurniture) {
  SafetyConfig checker;
  checker.end_effectors.side_clearance = 0.3;
  EXPECT_GT(checked_against(checker).end_effector, 0u);
}

}  // namespace
}  // namespace bodyfollow::fuzz
