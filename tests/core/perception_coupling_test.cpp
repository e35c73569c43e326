// Eqs. 2-3: perception-centred coupling through the controller's step.
#include <gtest/gtest.h>

#include "controller_rig.hpp"

namespace bodyfollow::core::testing {
namespace {

// Default head range: tilt [-0.98, 0.72], pan [-1.24, 1.24]; lambda_theta = 0.5.
constexpr double kTiltUp = 0.36;     // 0.5 * 0.72
constexpr double kTiltDown = -0.49;  // 0.5 * -0.98
constexpr double kPan = 0.62;        // 0.5 * 1.24

TEST(Eq2, HeadTiltAboveUpperThresholdRaisesTorso) {
  Rig rig;
  rig.head_to(0.0, 0.40);
  const StepResult r = rig.tick();
  EXPECT_DOUBLE_EQ(r.commands.torso.velocity, 0.07);
  EXPECT_EQ(r.explanation.torso.rule, Rule::eq2_head_tilt);
  EXPECT_EQ(r.explanation.torso.cause.boundary, Boundary::upper);
  EXPECT_NEAR(r.explanation.torso.cause.signal, 0.40, 1e-12);
  EXPECT_DOUBLE_EQ(r.explanation.torso.cause.threshold, kTiltUp);
}

TEST(Eq2, HeadTiltBelowLowerThresholdLowersTorso) {
  Rig rig;
  rig.head_to(0.0, -0.60);
  const StepResult r = rig.tick();
  EXPECT_DOUBLE_EQ(r.commands.torso.velocity, -0.07);
  EXPECT_EQ(r.explanation.torso.rule, Rule::eq2_head_tilt);
  EXPECT_EQ(r.explanation.torso.cause.boundary, Boundary::lower);
  EXPECT_DOUBLE_EQ(r.explanation.torso.cause.threshold, kTiltDown);
}

TEST(Eq2, ThresholdIsHalfTheTiltBoundInThatDirection) {
  for (const auto& [tilt, expected] : {std::pair{kTiltUp - 0.01, 0.0},
                                       {kTiltUp + 0.01, 0.07},
                                       {kTiltDown + 0.01, 0.0},
                                       {kTiltDown - 0.01, -0.07}}) {
    Rig rig;
    rig.head_to(0.0, tilt);
    EXPECT_DOUBLE_EQ(rig.tick().commands.torso.velocity, expected) << "tilt " << tilt;
  }
}

TEST(Eq2, TorsoPositionIntegratesTheRate) {
  Rig rig;
  rig.head_to(0.0, 0.40);
  static_cast<void>(rig.tick());  // first tick: dt = 0
  const StepResult r = rig.tick();
  EXPECT_NEAR(r.commands.torso.position, 0.15 + 0.07 * rig.period, 1e-12);
}

// Eq. 2 as written measures thresholds from tilt 0; with the 0.52 rad pitch offset a level
// headset maps to tilt -0.52, past the lower threshold -0.49 (docs/controller.md). The
// tilt_center knob measures from the level gaze instead.
TEST(Eq2, LevelHeadsetIsPastTheLowerThresholdAsWritten) {
  Rig rig;
  rig.look_at(0.0, 0.0);
  EXPECT_DOUBLE_EQ(rig.tick().commands.torso.velocity, -0.07);

  ControllerConfig centred;
  centred.perception_coupling.tilt_center = -0.52;
  Rig level(centred);
  level.look_at(0.0, 0.0);
  EXPECT_DOUBLE_EQ(level.tick().commands.torso.velocity, 0.0);
}

TEST(Eq2, UntrackedHeadsetDrivesNothing) {
  Rig rig;
  rig.head_to(0.0, 0.40);
  static_cast<void>(rig.tick());
  rig.input.headset.tracked = false;
  const StepResult r = rig.tick();
  EXPECT_EQ(r.commands.torso.velocity, 0.0);
  EXPECT_EQ(r.explanation.head.rule, Rule::tracking_lost);
  EXPECT_NEAR(r.commands.head.tilt, 0.40, 1e-12);  // the head holds
}

TEST(Eq3, HeadPanLeftRotatesBaseLeft) {
  Rig rig;
  rig.head_to(0.7, 0.0);
  const StepResult r = rig.tick();
  EXPECT_DOUBLE_EQ(r.commands.base.wz, 0.31);
  EXPECT_EQ(r.explanation.base_wz.rule, Rule::eq3_head_pan);
  EXPECT_EQ(r.explanation.base_wz.cause.boundary, Boundary::upper);
  EXPECT_DOUBLE_EQ(r.explanation.base_wz.cause.threshold, kPan);
  EXPECT_NEAR(r.explanation.base_wz.cause.signal, 0.7, 1e-12);
}

TEST(Eq3, HeadPanRightRotatesBaseRight) {
  Rig rig;
  rig.head_to(-0.7, 0.0);
  EXPECT_DOUBLE_EQ(rig.tick().commands.base.wz, -0.31);
}

TEST(Eq3, InsideThresholdNoRotation) {
  Rig rig;
  rig.head_to(kPan - 0.01, 0.0);
  const StepResult r = rig.tick();
  EXPECT_EQ(r.commands.base.wz, 0.0);
  EXPECT_EQ(r.explanation.base_wz.rule, Rule::none);
  EXPECT_EQ(r.explanation.rotation_term.rule, Rule::eq3_head_pan);  // evaluated, idle
}

TEST(Eq3, SlowModeUsesSlowRotationSpeed) {
  Rig rig;
  rig.perception.base_mode = BaseSpeedMode::slow;
  rig.head_to(0.7, 0.0);
  EXPECT_DOUBLE_EQ(rig.tick().commands.base.wz, 0.11);
}

TEST(Eq3, HysteresisKeepsRotatingUntilBackInsideTheBand) {
  ControllerConfig config;
  config.perception_coupling.pan_hysteresis = 0.1;
  Rig rig(config);
  rig.head_to(0.65, 0.0);
  EXPECT_DOUBLE_EQ(rig.tick().commands.base.wz, 0.31);
  rig.head_to(0.55, 0.0);
  EXPECT_DOUBLE_EQ(rig.tick().commands.base.wz, 0.31);  // inside 0.62 but within the band
  rig.head_to(0.50, 0.0);
  EXPECT_DOUBLE_EQ(rig.tick().commands.base.wz, 0.0);
}

}  // namespace
}  // namespace bodyfollow::core::testing
