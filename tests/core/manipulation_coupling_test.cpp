// Eqs. 4-5: manipulation-centred coupling through the controller's step. Default region in
// base_footprint: x [0.10, 0.70], y [-0.50, 0.50], z [0.50, 1.00] m.
#include <gtest/gtest.h>

#include "controller_rig.hpp"

namespace bodyfollow::core::testing {
namespace {

TEST(Eq4, EndEffectorAboveZmaxRaisesTorso) {
  Rig rig;
  const StepResult r = rig.activate_at(Side::left, {0.3, 0.2, 1.05});
  EXPECT_DOUBLE_EQ(r.commands.torso.velocity, 0.07);
  EXPECT_EQ(r.explanation.torso.rule, Rule::eq4_arm_height);
  EXPECT_EQ(r.explanation.torso.cause.arm, Side::left);
  EXPECT_EQ(r.explanation.torso.cause.boundary, Boundary::z_max);
  EXPECT_DOUBLE_EQ(r.explanation.torso.cause.signal, 1.05);
  EXPECT_DOUBLE_EQ(r.explanation.torso.cause.threshold, 1.00);
}

TEST(Eq4, EndEffectorBelowZminLowersTorso) {
  Rig rig;
  const StepResult r = rig.activate_at(Side::right, {0.3, -0.2, 0.45});
  EXPECT_DOUBLE_EQ(r.commands.torso.velocity, -0.07);
  EXPECT_EQ(r.explanation.torso.cause.arm, Side::right);
  EXPECT_EQ(r.explanation.torso.cause.boundary, Boundary::z_min);
}

TEST(Eq4, InsideRegionNoTorsoMotion) {
  Rig rig;
  const StepResult r = rig.activate_at(Side::left, {0.3, 0.2, 0.75});
  EXPECT_EQ(r.commands.torso.velocity, 0.0);
  EXPECT_EQ(r.explanation.torso.rule, Rule::none);
  EXPECT_EQ(r.explanation.torso_terms.arms[0].rule, Rule::eq4_arm_height);  // evaluated, idle
}

TEST(Eq4, PausedArmDoesNotContribute) {
  Rig rig;
  static_cast<void>(rig.activate_at(Side::left, {0.3, 0.2, 1.05}));
  const StepResult paused = rig.press(Side::left, &HandController::grip);
  EXPECT_EQ(paused.commands.arms[0].mode, ArmMode::paused);
  EXPECT_EQ(paused.commands.torso.velocity, 0.0);
  EXPECT_EQ(paused.explanation.torso_terms.arms[0].rule, Rule::none);
}

TEST(Eq4, HomePoseIsInsideTheRegion) {
  Rig rig;
  for (const Side side : kSides) {
    const StepResult r = rig.activate_at(side, side == Side::left ? kHomeLeft : kHomeRight);
    EXPECT_EQ(r.commands.torso.velocity, 0.0);
    EXPECT_EQ(r.commands.base.vx, 0.0);
    EXPECT_EQ(r.commands.base.vy, 0.0);
  }
}

TEST(Eq5, PastXmaxDrivesForward) {
  Rig rig;
  const StepResult r = rig.activate_at(Side::left, {0.75, 0.2, 0.75});
  EXPECT_DOUBLE_EQ(r.commands.base.vx, 0.10);
  EXPECT_EQ(r.commands.base.vy, 0.0);
  EXPECT_EQ(r.explanation.base_vx.rule, Rule::eq5_arm_reach);
  EXPECT_EQ(r.explanation.base_vx.cause.boundary, Boundary::x_max);
  EXPECT_EQ(r.explanation.base_vx.cause.arm, Side::left);
  EXPECT_DOUBLE_EQ(r.explanation.base_vx.cause.signal, 0.75);
  EXPECT_DOUBLE_EQ(r.explanation.base_vx.cause.threshold, 0.70);
}

TEST(Eq5, BelowXminDrivesBackward) {
  Rig rig;
  const StepResult r = rig.activate_at(Side::right, {0.05, -0.2, 0.75});
  EXPECT_DOUBLE_EQ(r.commands.base.vx, -0.10);
  EXPECT_EQ(r.explanation.base_vx.cause.boundary, Boundary::x_min);
}

TEST(Eq5, PastYmaxDrivesLeft) {
  Rig rig;
  const StepResult r = rig.activate_at(Side::left, {0.3, 0.55, 0.75});
  EXPECT_EQ(r.commands.base.vx, 0.0);
  EXPECT_DOUBLE_EQ(r.commands.base.vy, 0.10);
  EXPECT_EQ(r.explanation.base_vy.cause.boundary, Boundary::y_max);
}

TEST(Eq5, BelowYminDrivesRight) {
  Rig rig;
  const StepResult r = rig.activate_at(Side::right, {0.3, -0.55, 0.75});
  EXPECT_DOUBLE_EQ(r.commands.base.vy, -0.10);
  EXPECT_EQ(r.explanation.base_vy.cause.boundary, Boundary::y_min);
}

TEST(Eq5, BackwardWinsOverForward) {
  Rig rig;
  static_cast<void>(rig.activate_at(Side::left, {0.75, 0.2, 0.75}));      // forward
  const StepResult r = rig.activate_at(Side::right, {0.05, -0.2, 0.75});  // backward
  EXPECT_DOUBLE_EQ(r.commands.base.vx, -0.10);
  EXPECT_EQ(r.commands.base.vy, 0.0);
  EXPECT_EQ(r.explanation.base_vx.rule, Rule::eq7_priority);
  EXPECT_EQ(r.explanation.base_vx.cause.arm, Side::right);
  EXPECT_EQ(r.explanation.reach.active, 2);
}

TEST(Eq5, SlowModeUsesSlowTranslationSpeed) {
  Rig rig;
  rig.perception.base_mode = BaseSpeedMode::slow;
  EXPECT_DOUBLE_EQ(rig.activate_at(Side::left, {0.75, 0.2, 0.75}).commands.base.vx, 0.03);
}

TEST(Eq5, RegionReadsTheTargetByDefaultOrTheMeasuredPose) {
  // The hand is pushed 0.6 m forward: the target passes x_max while the arm (IK) lags.
  Rig rig;
  static_cast<void>(rig.activate_at(Side::left, kHomeLeft));
  EXPECT_DOUBLE_EQ(rig.move_hand(Side::left, {0.6, 0.0, 0.0}).commands.base.vx, 0.10);

  ControllerConfig measured;
  measured.manipulation_coupling.signal = ArmSignal::measured;
  Rig lagging(measured);
  static_cast<void>(lagging.activate_at(Side::left, kHomeLeft));
  EXPECT_EQ(lagging.move_hand(Side::left, {0.6, 0.0, 0.0}).commands.base.vx, 0.0);
}

}  // namespace
}  // namespace bodyfollow::core::testing
