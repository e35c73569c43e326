// Table I, row by row: the same operator action under the baseline and the coupled
// egocentric mapping.
#include <gtest/gtest.h>

#include "controller_rig.hpp"

namespace bodyfollow::core::testing {
namespace {

const ControllerConfig kBaseline = with_modes(all_channels(ChannelMode::baseline));
const ControllerConfig kCoupled = with_modes(all_channels(ChannelMode::coupled));

TEST(TableI, Head_BothMappingsFollowTheHeadsetPose) {
  for (const ControllerConfig& config : {kBaseline, kCoupled}) {
    Rig rig(config);
    rig.look_at(0.3, 0.2);
    const StepResult r = rig.tick();
    EXPECT_NEAR(r.commands.head.pan, 0.3, 1e-12);
    EXPECT_NEAR(r.commands.head.tilt, 0.2 - 0.52, 1e-12);
    EXPECT_EQ(r.explanation.head.rule, Rule::headset);
  }
}

TEST(TableI, Head_CoupledPitchYawAlsoDriveTorsoAndBaseRotation) {
  Rig coupled(kCoupled);
  Rig baseline(kBaseline);
  for (Rig* rig : {&coupled, &baseline}) rig->head_to(0.8, 0.5);
  const StepResult c = coupled.tick();
  const StepResult b = baseline.tick();
  EXPECT_DOUBLE_EQ(c.commands.torso.velocity, 0.07);
  EXPECT_DOUBLE_EQ(c.commands.base.wz, 0.31);
  EXPECT_EQ(b.commands.torso.velocity, 0.0);
  EXPECT_EQ(b.commands.base.wz, 0.0);
  EXPECT_EQ(b.explanation.torso_terms.head.rule, Rule::none);  // not even evaluated
}

TEST(TableI, Arms_BothMappingsFollowTheControllerPose) {
  for (const ControllerConfig& config : {kBaseline, kCoupled}) {
    Rig rig(config);
    static_cast<void>(rig.activate_at(Side::right, kHomeRight));
    const StepResult r = rig.move_hand(Side::right, {0.1, -0.05, 0.02});
    const Vec3 p = r.commands.arms[1].X_B_EE_target.p;
    EXPECT_NEAR(p.x, kHomeRight.x + 0.1, 1e-12);
    EXPECT_NEAR(p.y, kHomeRight.y - 0.05, 1e-12);
    EXPECT_NEAR(p.z, kHomeRight.z + 0.02, 1e-12);
    EXPECT_EQ(r.explanation.arms[1].rule, Rule::clutch);
  }
}

TEST(TableI, Arms_CoupledEndEffectorAlsoDrivesTorsoAndBaseTranslation) {
  Rig coupled(kCoupled);
  Rig baseline(kBaseline);
  for (Rig* rig : {&coupled, &baseline}) {
    static_cast<void>(rig->activate_at(Side::left, kHomeLeft));
  }
  const Vec3 push{0.6, 0.0, 0.4};  // x 0.774 > 0.70, z 1.091 > 1.00
  const StepResult c = coupled.move_hand(Side::left, push);
  const StepResult b = baseline.move_hand(Side::left, push);
  EXPECT_DOUBLE_EQ(c.commands.base.vx, 0.10);
  EXPECT_DOUBLE_EQ(c.commands.torso.velocity, 0.07);
  EXPECT_EQ(b.commands.base.vx, 0.0);
  EXPECT_EQ(b.commands.torso.velocity, 0.0);
  EXPECT_EQ(b.commands.arms[0].X_B_EE_target, c.commands.arms[0].X_B_EE_target);
}

TEST(TableI, Torso_BaselineRightTouchpad) {
  Rig rig(kBaseline);
  const StepResult r = rig.press_pad(Side::right, 0.0, 0.9);
  EXPECT_DOUBLE_EQ(r.commands.torso.position, 0.20);
  EXPECT_EQ(r.commands.torso.velocity, 0.0);
  EXPECT_EQ(r.explanation.torso.rule, Rule::touchpad);
  EXPECT_DOUBLE_EQ(r.explanation.torso_terms.step, 0.05);
}

TEST(TableI, Torso_CoupledIgnoresTheTouchpadAndFollowsHeadPitchOrEndEffectorHeight) {
  Rig rig(kCoupled);
  const StepResult pressed = rig.press_pad(Side::right, 0.0, 0.9);
  EXPECT_DOUBLE_EQ(pressed.commands.torso.position, 0.15);
  EXPECT_EQ(pressed.presses.count, 1);  // still an event for the metrics

  rig.head_to(0.0, 0.40);
  EXPECT_EQ(rig.tick().explanation.torso.rule, Rule::eq2_head_tilt);
  rig.head_to(0.0, 0.0);
  EXPECT_EQ(rig.activate_at(Side::left, {0.3, 0.2, 1.05}).explanation.torso.rule,
            Rule::eq4_arm_height);
}

TEST(TableI, BaseRotation_BaselineRightTouchpad) {
  Rig rig(kBaseline);
  rig.hand(Side::right).touchpad = {0.8, 0.1, true};
  const StepResult r = rig.tick();
  EXPECT_DOUBLE_EQ(r.commands.base.wz, -0.31);  // right: clockwise
  EXPECT_EQ(r.explanation.base_wz.rule, Rule::touchpad);
  rig.hand(Side::right).touchpad = {-0.8, 0.1, true};
  EXPECT_DOUBLE_EQ(rig.tick().commands.base.wz, 0.31);
}

TEST(TableI, BaseRotation_CoupledIgnoresTheTouchpadAndFollowsHeadYaw) {
  Rig rig(kCoupled);
  rig.hand(Side::right).touchpad = {0.8, 0.1, true};
  EXPECT_EQ(rig.tick().commands.base.wz, 0.0);
  rig.hand(Side::right).touchpad = {};
  rig.head_to(-0.7, 0.0);
  const StepResult r = rig.tick();
  EXPECT_DOUBLE_EQ(r.commands.base.wz, -0.31);
  EXPECT_EQ(r.explanation.base_wz.rule, Rule::eq3_head_pan);
}

TEST(TableI, BaseTranslation_BaselineLeftTouchpad) {
  Rig rig(kBaseline);
  rig.hand(Side::left).touchpad = {0.0, 0.9, true};
  StepResult r = rig.tick();
  EXPECT_DOUBLE_EQ(r.commands.base.vx, 0.10);
  EXPECT_EQ(r.commands.base.vy, 0.0);
  EXPECT_EQ(r.explanation.base_vx.rule, Rule::touchpad);

  rig.hand(Side::left).touchpad = {0.9, 0.0, true};  // right
  r = rig.tick();
  EXPECT_EQ(r.commands.base.vx, 0.0);
  EXPECT_DOUBLE_EQ(r.commands.base.vy, -0.10);

  rig.hand(Side::left).touchpad = {-0.6, -0.6, true};  // backward-left diagonal, 0.10 overall
  r = rig.tick();
  EXPECT_DOUBLE_EQ(r.commands.base.vx, -0.10 / std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(r.commands.base.vy, 0.10 / std::sqrt(2.0));
}

TEST(TableI, BaseTranslation_CoupledIgnoresTheTouchpadAndFollowsWorkspaceBoundaries) {
  Rig rig(kCoupled);
  rig.hand(Side::left).touchpad = {0.0, 0.9, true};
  EXPECT_EQ(rig.tick().commands.base.vx, 0.0);
  rig.hand(Side::left).touchpad = {};
  const StepResult r = rig.activate_at(Side::right, {0.3, -0.55, 0.75});
  EXPECT_DOUBLE_EQ(r.commands.base.vy, -0.10);
  EXPECT_EQ(r.explanation.base_vy.rule, Rule::eq5_arm_reach);
}

}  // namespace
}  // namespace bodyfollow::core::testing
