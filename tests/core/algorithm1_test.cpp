// Algorithm 1 (the baseline hybrid interface): head mapping, arm clutch, homing, gripper,
// touchpad presses and events.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "controller_rig.hpp"

namespace bodyfollow::core::testing {
namespace {

const ControllerConfig kBaseline = with_modes(all_channels(ChannelMode::baseline));

TEST(Alg1Head, LevelHeadsetLooksThirtyDegreesDown) {
  Rig rig(kBaseline);
  rig.look_at(0.0, 0.0);
  EXPECT_NEAR(rig.tick().commands.head.tilt, -0.52, 1e-12);
}

TEST(Alg1Head, RollDoesNotReachTheHead) {
  Rig rig(kBaseline);
  const Eigen::Quaterniond q = to_eigen(look(0.2, 0.1)) *
                               Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()));
  rig.input.headset.R_O_H = to_quat(q);
  const StepResult r = rig.tick();
  EXPECT_NEAR(r.commands.head.pan, 0.2, 1e-12);
  EXPECT_NEAR(r.commands.head.tilt, 0.1 - 0.52, 1e-12);
}

TEST(Alg1Head, ClampedToTheLimitsAndReported) {
  Rig rig(kBaseline);
  rig.look_at(1.5, -1.0);
  const StepResult r = rig.tick();
  EXPECT_DOUBLE_EQ(r.commands.head.pan, 1.24);
  EXPECT_DOUBLE_EQ(r.commands.head.tilt, -0.98);
  EXPECT_TRUE(r.explanation.head.pan_clamped);
  EXPECT_TRUE(r.explanation.head.tilt_clamped);
  EXPECT_NEAR(r.explanation.head.pan_mapped, 1.5, 1e-12);
}

TEST(Alg1Head, OptionalLowPassFilter) {
  ControllerConfig config = kBaseline;
  config.head.filter_time_constant = 0.1;
  Rig rig(config);
  rig.head_to(0.0, 0.0);
  static_cast<void>(rig.tick());  // starts from the measured head (pan 0, tilt 0)
  rig.head_to(0.5, 0.0);
  const StepResult r = rig.tick();
  EXPECT_NEAR(r.commands.head.pan, 0.5 * (1.0 - std::exp(-0.01 / 0.1)), 1e-12);
  EXPECT_TRUE(r.explanation.head.filtered);
}

TEST(Alg1Arms, GripTogglesActiveAndPaused) {
  Rig rig(kBaseline);
  EXPECT_EQ(rig.tick().commands.arms[0].mode, ArmMode::paused);
  StepResult r = rig.press(Side::left, &HandController::grip);
  EXPECT_EQ(r.commands.arms[0].mode, ArmMode::active);
  EXPECT_EQ(r.explanation.arms[0].transition, ArmTransition::activated);
  EXPECT_EQ(r.commands.arms[1].mode, ArmMode::paused);
  r = rig.press(Side::left, &HandController::grip);
  EXPECT_EQ(r.commands.arms[0].mode, ArmMode::paused);
  EXPECT_EQ(r.explanation.arms[0].transition, ArmTransition::paused);
}

TEST(Alg1Arms, HoldingGripIsOnePress) {
  Rig rig(kBaseline);
  rig.hand(Side::left).grip = true;
  static_cast<void>(rig.tick());  // the first tick only sets the reference: no press
  EXPECT_EQ(rig.tick().commands.arms[0].mode, ArmMode::paused);
  rig.hand(Side::left).grip = false;
  static_cast<void>(rig.tick());
  rig.hand(Side::left).grip = true;
  for (int i = 0; i < 5; ++i) EXPECT_EQ(rig.tick().commands.arms[0].mode, ArmMode::active);
}

TEST(Alg1Arms, TargetFollowsScaledControllerDisplacementSinceActivation) {
  ControllerConfig config = kBaseline;
  config.arms.translation_scale = 2.0;
  Rig rig(config);
  static_cast<void>(rig.tick());
  rig.hand(Side::left).X_O_C.p = {1.0, 1.0, 1.0};  // where the hand is does not matter
  const StepResult on = rig.activate_at(Side::left, kHomeLeft);
  EXPECT_EQ(on.commands.arms[0].X_B_EE_target.p, kHomeLeft);
  const Vec3 p = rig.move_hand(Side::left, {0.05, 0.0, -0.02}).commands.arms[0].X_B_EE_target.p;
  EXPECT_NEAR(p.x, kHomeLeft.x + 0.10, 1e-12);
  EXPECT_NEAR(p.y, kHomeLeft.y, 1e-12);
  EXPECT_NEAR(p.z, kHomeLeft.z - 0.04, 1e-12);
}

TEST(Alg1Arms, RotationIsRelativeToActivation) {
  Rig rig(kBaseline);
  const Eigen::Quaterniond q_EE(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()));
  rig.arm(Side::left).X_B_EE.q = to_quat(q_EE);
  static_cast<void>(rig.activate_at(Side::left, kHomeLeft));
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
  rig.hand(Side::left).X_O_C.q = to_quat(turn);
  const Quat q = rig.tick().commands.arms[0].X_B_EE_target.q;
  EXPECT_TRUE(to_eigen(q).isApprox(turn * q_EE, 1e-12));

  ControllerConfig held = kBaseline;
  held.arms.follow_rotation = false;
  Rig fixed(held);
  fixed.arm(Side::left).X_B_EE.q = to_quat(q_EE);
  static_cast<void>(fixed.activate_at(Side::left, kHomeLeft));
  fixed.hand(Side::left).X_O_C.q = to_quat(turn);
  EXPECT_TRUE(to_eigen(fixed.tick().commands.arms[0].X_B_EE_target.q).isApprox(q_EE, 1e-12));
}

TEST(Alg1Arms, ReactivationNeverJumps) {
  Rig rig(kBaseline);
  static_cast<void>(rig.activate_at(Side::left, kHomeLeft));
  static_cast<void>(rig.move_hand(Side::left, {0.1, 0.0, 0.0}));
  static_cast<void>(rig.press(Side::left, &HandController::grip));  // pause
  static_cast<void>(rig.move_hand(Side::left, {0.4, 0.3, -0.2}));   // hand moves while paused
  const Vec3 reached{0.27, 0.22, 0.69};                             // where IK got the arm
  const StepResult r = rig.activate_at(Side::left, reached);
  EXPECT_EQ(r.commands.arms[0].X_B_EE_target.p, reached);
  EXPECT_EQ(rig.tick().commands.arms[0].X_B_EE_target.p, reached);
}

TEST(Alg1Arms, TargetRidesWithTheTorsoUnlessConfiguredOtherwise) {
  for (const bool rides : {true, false}) {
    ControllerConfig config = kBaseline;
    config.arms.target_follows_torso = rides;
    Rig rig(config);
    static_cast<void>(rig.activate_at(Side::left, kHomeLeft));
    rig.robot.torso = 0.25;
    const double z = rig.tick().commands.arms[0].X_B_EE_target.p.z;
    EXPECT_NEAR(z, kHomeLeft.z + (rides ? 0.10 : 0.0), 1e-12) << rides;
  }
}

TEST(Alg1Arms, MenuHomesThenPauses) {
  Rig rig(kBaseline);
  static_cast<void>(rig.activate_at(Side::left, kHomeLeft));
  rig.arm(Side::left).q = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  StepResult r = rig.press(Side::left, &HandController::menu);
  EXPECT_EQ(r.commands.arms[0].mode, ArmMode::homing);
  EXPECT_EQ(r.explanation.arms[0].transition, ArmTransition::homing_started);
  EXPECT_EQ(r.commands.arms[0].q_home, ArmConfig{}.home);
  EXPECT_FALSE(r.explanation.arms[0].in_active_set);
  EXPECT_EQ(rig.tick().commands.arms[0].mode, ArmMode::homing);
  rig.arm(Side::left).q = ArmConfig{}.home;
  r = rig.tick();
  EXPECT_EQ(r.commands.arms[0].mode, ArmMode::paused);
  EXPECT_EQ(r.explanation.arms[0].transition, ArmTransition::homed);
}

TEST(Alg1Arms, HomingEndsPausedAfterTheTimeout) {
  Rig rig(kBaseline);
  rig.arm(Side::left).q = {};
  static_cast<void>(rig.press(Side::left, &HandController::menu));
  rig.t += 10.0;
  const StepResult r = rig.tick();
  EXPECT_EQ(r.commands.arms[0].mode, ArmMode::paused);
  EXPECT_EQ(r.explanation.arms[0].transition, ArmTransition::homing_timed_out);
}

TEST(Alg1Arms, GripDuringHomingActivates) {
  Rig rig(kBaseline);
  rig.arm(Side::left).q = {};
  static_cast<void>(rig.press(Side::left, &HandController::menu));
  const StepResult r = rig.press(Side::left, &HandController::grip);
  EXPECT_EQ(r.commands.arms[0].mode, ArmMode::active);
}

TEST(Alg1Arms, TriggerTogglesTheGripperWhileActiveOnly) {
  Rig rig(kBaseline);
  StepResult r = rig.press(Side::right, &HandController::trigger);
  EXPECT_EQ(r.commands.arms[1].gripper, GripperCommand::open);
  EXPECT_TRUE(r.explanation.arms[1].trigger_ignored);
  static_cast<void>(rig.press(Side::right, &HandController::grip));
  r = rig.press(Side::right, &HandController::trigger);
  EXPECT_EQ(r.commands.arms[1].gripper, GripperCommand::closed);
  EXPECT_TRUE(r.explanation.arms[1].gripper_toggled);
  EXPECT_EQ(rig.tick().commands.arms[1].gripper, GripperCommand::closed);  // edge, not level
  EXPECT_EQ(rig.press(Side::right, &HandController::trigger).commands.arms[1].gripper,
            GripperCommand::open);
}

TEST(Alg1Arms, TrackingLossHoldsTheTargetAndRelatchesWithoutJump) {
  Rig rig;
  static_cast<void>(rig.activate_at(Side::left, kHomeLeft));
  const Vec3 before = rig.move_hand(Side::left, {0.5, 0.0, 0.0}).commands.arms[0].X_B_EE_target.p;
  rig.hand(Side::left).tracked = false;
  rig.hand(Side::left).X_O_C.p = {9.0, 9.0, 9.0};
  StepResult r = rig.tick();
  EXPECT_EQ(r.explanation.arms[0].transition, ArmTransition::tracking_lost);
  EXPECT_EQ(r.commands.arms[0].X_B_EE_target.p, before);
  EXPECT_FALSE(r.explanation.arms[0].in_active_set);
  EXPECT_EQ(r.commands.base.vx, 0.0);  // the held target past x_max drives nothing
  rig.hand(Side::left).tracked = true;
  rig.arm(Side::left).X_B_EE.p = {0.5, 0.22, 0.69};
  r = rig.tick();
  EXPECT_EQ(r.explanation.arms[0].transition, ArmTransition::tracking_regained);
  EXPECT_EQ(r.commands.arms[0].X_B_EE_target.p, (Vec3{0.5, 0.22, 0.69}));
}

TEST(Alg1Torso, StepIsEdgeTriggered) {
  Rig rig(kBaseline);
  static_cast<void>(rig.tick());
  rig.hand(Side::right).touchpad = {0.0, 0.9, true};
  for (int i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(rig.tick().commands.torso.position, 0.20);
  rig.hand(Side::right).touchpad = {0.0, -0.9, true};  // slide to down: a new press
  EXPECT_DOUBLE_EQ(rig.tick().commands.torso.position, 0.15);
}

TEST(Alg1Torso, LowerGuardStopsDownwardSteps) {
  Rig rig(kBaseline);
  rig.robot.torso = 0.10;
  StepResult r = rig.press_pad(Side::right, 0.0, -0.9);
  EXPECT_DOUBLE_EQ(r.commands.torso.position, 0.07);  // cut at the guard
  EXPECT_TRUE(r.explanation.torso.at_limit);
  r = rig.press_pad(Side::right, 0.0, -0.9);
  EXPECT_DOUBLE_EQ(r.commands.torso.position, 0.07);
  EXPECT_TRUE(r.explanation.torso.at_limit);
  EXPECT_DOUBLE_EQ(rig.press_pad(Side::right, 0.0, 0.9).commands.torso.position, 0.12);
}

TEST(Alg1Torso, BelowTheGuardOnlyUpwardStepsMove) {
  Rig rig(kBaseline);
  rig.robot.torso = 0.0;
  EXPECT_DOUBLE_EQ(rig.press_pad(Side::right, 0.0, -0.9).commands.torso.position, 0.0);
  EXPECT_DOUBLE_EQ(rig.press_pad(Side::right, 0.0, 0.9).commands.torso.position, 0.05);
}

TEST(Alg1Torso, UpperLimitCutsTheStep) {
  Rig rig(kBaseline);
  rig.robot.torso = 0.33;
  const StepResult r = rig.press_pad(Side::right, 0.0, 0.9);
  EXPECT_DOUBLE_EQ(r.commands.torso.position, 0.35);
  EXPECT_TRUE(r.explanation.torso.at_limit);
}

TEST(Alg1Touchpad, PressNeedsTheClickAndTheDeadZone) {
  Rig rig(kBaseline);
  rig.hand(Side::left).touchpad = {0.0, 0.9, false};  // touched, not pressed
  EXPECT_EQ(rig.tick().commands.base.vx, 0.0);
  rig.hand(Side::left).touchpad = {0.05, 0.08, true};  // pressed inside the dead zone
  EXPECT_EQ(rig.tick().commands.base.vx, 0.0);
  rig.hand(Side::left).touchpad = {0.0, 0.15, true};
  EXPECT_DOUBLE_EQ(rig.tick().commands.base.vx, 0.10);
}

TEST(Alg1Touchpad, RightPadNeedsOneAxisToDominate) {
  Rig rig(kBaseline);
  rig.hand(Side::right).touchpad = {0.6, 0.5, true};  // neither exceeds the other by 0.2
  const StepResult r = rig.tick();
  EXPECT_EQ(r.commands.base.wz, 0.0);
  EXPECT_DOUBLE_EQ(r.commands.torso.position, 0.15);
  EXPECT_EQ(r.presses.count, 0);
}

TEST(Alg1Touchpad, LeftPadDominantAxisIsStraightElseDiagonal) {
  Rig rig(kBaseline);
  rig.hand(Side::left).touchpad = {0.5, 0.9, true};  // y dominates: straight forward
  StepResult r = rig.tick();
  EXPECT_DOUBLE_EQ(r.commands.base.vx, 0.10);
  EXPECT_EQ(r.commands.base.vy, 0.0);
  rig.hand(Side::left).touchpad = {0.6, 0.7, true};  // forward-right diagonal
  r = rig.tick();
  EXPECT_DOUBLE_EQ(r.commands.base.vx, 0.10 / std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(r.commands.base.vy, -0.10 / std::sqrt(2.0));
}

TEST(Alg1Events, EveryPressIsAnEventWithChannelAndDirection) {
  Rig rig(kBaseline);
  static_cast<void>(rig.tick());
  rig.hand(Side::left).grip = true;
  rig.hand(Side::left).trigger = true;
  rig.hand(Side::right).menu = true;
  rig.hand(Side::left).touchpad = {-0.6, 0.7, true};
  rig.hand(Side::right).touchpad = {0.0, -0.9, true};
  const StepResult r = rig.tick();
  const std::vector<PressEvent> expected{
      {Side::left, Button::grip, PadDirection::none},
      {Side::left, Button::trigger, PadDirection::none},
      {Side::left, Button::touchpad, PadDirection::up_left},
      {Side::right, Button::menu, PadDirection::none},
      {Side::right, Button::touchpad, PadDirection::down},
  };
  EXPECT_EQ(std::vector<PressEvent>(r.presses.view().begin(), r.presses.view().end()), expected);
  EXPECT_EQ(rig.tick().presses.count, 0);  // held: no new edges
}

}  // namespace
}  // namespace bodyfollow::core::testing
