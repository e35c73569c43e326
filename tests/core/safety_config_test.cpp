// The safety configuration: defaults valid and as documented; bad values rejected with the
// key path at construction.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "bodyfollow/core/arm_config.hpp"
#include "bodyfollow/core/safety_layer.hpp"

namespace bodyfollow::core {
namespace {

TEST(SafetyConfig, DefaultsAreValidAndThePeersNumbers) {
  const SafetyConfig c;
  EXPECT_TRUE(config::validate(c).empty());
  EXPECT_EQ(c.watchdog.timeout, 0.1);             // MoveIt Servo incoming_command_timeout
  EXPECT_EQ(c.singularity.slow_condition, 17.0);  // MoveIt Servo
  EXPECT_EQ(c.singularity.halt_condition, 30.0);
  EXPECT_EQ(c.joints.arm_margin[1], 0.1);  // MoveIt Servo joint_limit_margin
  EXPECT_EQ(c.base.slow_distance, 0.5);    // public baseline collision threshold
}

TEST(SafetyConfig, TheHomePoseIsInsideTheMargins) {
  const SafetyConfig c;
  const ArmJoints home = ArmConfig{}.home;
  for (std::size_t k = 0; k < kArmJointCount; ++k) {
    EXPECT_GT(home[k], c.joints.arm_lower[k] + c.joints.arm_margin[k]) << k;
    EXPECT_LT(home[k], c.joints.arm_upper[k] - c.joints.arm_margin[k]) << k;
  }
}

TEST(SafetyConfig, CrossFieldRulesAreChecked) {
  SafetyConfig c;
  c.singularity.slow_condition = 40.0;
  c.base.stop_distance = 0.6;
  c.joints.arm_margin[2] = 0.5;
  c.joints.arm_lower[2] = 3.5;
  const auto problems = config::validate(c);
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_EQ(problems[0].path, "base.stop_distance");
  EXPECT_EQ(problems[1].path, "joints.arm_lower + 2 arm_margin");
  EXPECT_EQ(problems[2].path, "singularity.slow_condition");
}

// The hand comes down inside top_clearance only to touch_clearance: the touch must lie below
// the zone's edge.
TEST(SafetyConfig, TheTouchClearanceMustBeBelowTheTopClearance) {
  SafetyConfig c;
  c.end_effectors.touch_clearance = c.end_effectors.top_clearance;
  const auto problems = config::validate(c);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].path, "end_effectors.touch_clearance");
}

TEST(SafetyConfig, TheLayerRefusesAnInvalidConfiguration) {
  SafetyConfig c;
  c.watchdog.timeout = -1.0;
  try {
    const SafetyLayer layer(c);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("watchdog.timeout"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace bodyfollow::core
