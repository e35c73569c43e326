// Per-channel modes (baseline / coupled / both), switchable at run time, and the
// perception blocks applied after every rule.
#include <gtest/gtest.h>

#include "controller_rig.hpp"

namespace bodyfollow::core::testing {
namespace {

const ControllerConfig kBoth = with_modes(all_channels(ChannelMode::both));

TEST(Modes, BothCouplesWhileTheTouchpadIsReleased) {
  Rig rig(kBoth);
  rig.head_to(0.7, 0.40);
  const StepResult r = rig.tick();
  EXPECT_DOUBLE_EQ(r.commands.base.wz, 0.31);
  EXPECT_DOUBLE_EQ(r.commands.torso.velocity, 0.07);
}

TEST(Modes, BothTorsoTouchpadOverridesCouplingWhilePressed) {
  Rig rig(kBoth);
  rig.start();
  rig.head_to(0.0, 0.40);  // eq. 2 wants up
  rig.hand(Side::right).touchpad = {0.0, -0.9, true};
  StepResult r = rig.tick();
  EXPECT_EQ(r.commands.torso.velocity, 0.0);
  EXPECT_DOUBLE_EQ(r.commands.torso.position, 0.10);  // the step, not the rate
  EXPECT_EQ(r.explanation.torso.rule, Rule::touchpad);
  EXPECT_TRUE(r.explanation.torso.touchpad_override);
  r = rig.tick();  // still pressed: the touchpad keeps the channel, no new step
  EXPECT_EQ(r.commands.torso.velocity, 0.0);
  EXPECT_DOUBLE_EQ(r.commands.torso.position, 0.10);
  rig.hand(Side::right).touchpad = {};
  EXPECT_DOUBLE_EQ(rig.tick().commands.torso.velocity, 0.07);  // released: coupling again
}

TEST(Modes, BothRotationTouchpadOverridesHeadPan) {
  Rig rig(kBoth);
  rig.head_to(0.7, 0.0);  // eq. 3 wants left
  rig.hand(Side::right).touchpad = {0.9, 0.0, true};
  const StepResult r = rig.tick();
  EXPECT_DOUBLE_EQ(r.commands.base.wz, -0.31);
  EXPECT_TRUE(r.explanation.base_wz.touchpad_override);
}

TEST(Modes, BothTranslationTouchpadOverridesEveryTranslationAxis) {
  Rig rig(kBoth);
  static_cast<void>(rig.activate_at(Side::left, {0.3, 0.55, 0.75}));  // eq. 5 wants left
  rig.hand(Side::left).touchpad = {0.0, 0.9, true};                   // pad: forward
  const StepResult r = rig.tick();
  EXPECT_DOUBLE_EQ(r.commands.base.vx, 0.10);
  EXPECT_EQ(r.commands.base.vy, 0.0);  // no coupled sideways mixed in
  EXPECT_EQ(r.explanation.base_vy.rule, Rule::touchpad);
}

TEST(Modes, MixedModesPerChannel) {
  ChannelModes modes = all_channels(ChannelMode::baseline);
  modes.base_rotation = ChannelMode::coupled;
  Rig rig(with_modes(modes));
  rig.head_to(0.7, 0.40);
  const StepResult r = rig.press_pad(Side::right, 0.0, 0.9);
  EXPECT_DOUBLE_EQ(r.commands.base.wz, 0.31);         // coupled channel
  EXPECT_EQ(r.commands.torso.velocity, 0.0);          // baseline channel: no eq. 2
  EXPECT_DOUBLE_EQ(r.commands.torso.position, 0.20);  // but the step
}

TEST(Modes, SetModesTakesEffectOnTheNextStepAndIsRecorded) {
  Rig rig(with_modes(all_channels(ChannelMode::baseline)));
  rig.head_to(0.7, 0.0);
  EXPECT_EQ(rig.tick().commands.base.wz, 0.0);
  rig.controller.set_modes(all_channels(ChannelMode::coupled));
  const StepResult r = rig.tick();
  EXPECT_DOUBLE_EQ(r.commands.base.wz, 0.31);
  EXPECT_EQ(r.explanation.modes, all_channels(ChannelMode::coupled));
}

TEST(Perception, BlockedDirectionIsZeroedAndReported) {
  Rig rig;
  rig.perception.blocked.forward = true;
  rig.perception.blocked.turn_left = true;
  rig.head_to(0.7, 0.0);
  const StepResult r = rig.activate_at(Side::left, {0.75, 0.2, 0.75});
  EXPECT_EQ(r.commands.base.vx, 0.0);
  EXPECT_TRUE(r.explanation.base_vx.blocked);
  EXPECT_EQ(r.explanation.base_vx.rule, Rule::eq5_arm_reach);  // what wanted to move it
  EXPECT_EQ(r.commands.base.wz, 0.0);
  EXPECT_TRUE(r.explanation.base_wz.blocked);
}

TEST(Perception, OtherDirectionsStayAllowed) {
  Rig rig;
  rig.perception.blocked.forward = true;
  EXPECT_DOUBLE_EQ(rig.activate_at(Side::left, {0.05, 0.2, 0.75}).commands.base.vx, -0.10);
}

TEST(Perception, TorsoBlockStopsRateAndSteps) {
  Rig rig(with_modes(all_channels(ChannelMode::both)));
  rig.perception.blocked.torso_down = true;
  rig.head_to(0.0, -0.60);
  StepResult r = rig.tick();
  EXPECT_EQ(r.commands.torso.velocity, 0.0);
  EXPECT_TRUE(r.explanation.torso.blocked);
  rig.head_to(0.0, 0.0);
  r = rig.press_pad(Side::right, 0.0, -0.9);
  EXPECT_DOUBLE_EQ(r.commands.torso.position, 0.15);
  EXPECT_TRUE(r.explanation.torso.blocked);
}

TEST(Torso, CoupledRateStopsAtTheRangeEndAndReportsIt) {
  Rig rig;
  rig.robot.torso = 0.3495;
  rig.head_to(0.0, 0.40);
  static_cast<void>(rig.tick());
  StepResult r = rig.tick();  // 0.3495 + 0.0007 cut at 0.35
  EXPECT_DOUBLE_EQ(r.commands.torso.position, 0.35);
  EXPECT_TRUE(r.explanation.torso.at_limit);
  r = rig.tick();
  EXPECT_EQ(r.commands.torso.velocity, 0.0);
  EXPECT_TRUE(r.explanation.torso.at_limit);
}

}  // namespace
}  // namespace bodyfollow::core::testing
