// Rejected inputs: a status naming the field, a safe hold, and the state left untouched.
#include <gtest/gtest.h>

#include <limits>

#include "controller_rig.hpp"

namespace bodyfollow::core::testing {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A rig that is moving on every channel, so a hold is visible.
Rig moving_rig() {
  Rig rig;
  rig.head_to(0.7, 0.40);
  static_cast<void>(rig.activate_at(Side::left, {0.65, 0.2, 0.75}));
  static_cast<void>(rig.move_hand(Side::left, {0.01, 0.0, 0.0}));
  return rig;
}

void expect_safe_hold(const StepResult& r, const ControllerState& before) {
  EXPECT_TRUE(r.commands.targets_valid);
  EXPECT_EQ(r.commands.torso.velocity, 0.0);
  EXPECT_EQ(r.commands.base.vx, 0.0);
  EXPECT_EQ(r.commands.base.vy, 0.0);
  EXPECT_EQ(r.commands.base.wz, 0.0);
  EXPECT_EQ(r.commands.torso.position, before.torso_target);
  EXPECT_EQ(r.commands.head.pan, before.head.pan);
  EXPECT_EQ(r.commands.head.tilt, before.head.tilt);
  for (const Side side : kSides) {
    EXPECT_EQ(r.commands.arms[index(side)].X_B_EE_target, before.arms[index(side)].X_B_EE_target);
    EXPECT_EQ(r.commands.arms[index(side)].mode, before.arms[index(side)].mode);
  }
  EXPECT_EQ(r.presses.count, 0);
  EXPECT_EQ(r.explanation.torso.rule, Rule::safe_hold);
  EXPECT_EQ(r.explanation.base_vx.rule, Rule::safe_hold);
}

TEST(Reject, NaNInTheHeadset) {
  Rig rig = moving_rig();
  const ControllerState before = rig.controller.state();
  rig.input.headset.R_O_H.x = kNaN;
  const StepResult r = rig.tick();
  EXPECT_EQ(r.status, StepStatus::rejected_non_finite);
  EXPECT_EQ(r.fault.field, InputField::headset_orientation);
  expect_safe_hold(r, before);
  EXPECT_EQ(rig.controller.state(), before);
}

TEST(Reject, NonUnitQuaternionReportsItsNorm) {
  Rig rig = moving_rig();
  const ControllerState before = rig.controller.state();
  rig.hand(Side::right).X_O_C.q = {0.9, 0.0, 0.0, 0.0};
  const StepResult r = rig.tick();
  EXPECT_EQ(r.status, StepStatus::rejected_non_unit_quaternion);
  EXPECT_EQ(r.fault.field, InputField::hand_pose_right);
  EXPECT_DOUBLE_EQ(r.fault.value, 0.9);
  expect_safe_hold(r, before);
}

TEST(Reject, InfinityInAMeasuredEndEffector) {
  Rig rig = moving_rig();
  const ControllerState before = rig.controller.state();
  rig.arm(Side::left).X_B_EE.p.y = -kInf;
  const StepResult r = rig.tick();
  EXPECT_EQ(r.status, StepStatus::rejected_non_finite);
  EXPECT_EQ(r.fault.field, InputField::end_effector_left);
  expect_safe_hold(r, before);
}

TEST(Reject, NaNInTouchpadJointsAndOdometry) {
  const auto check = [](auto corrupt, InputField field) {
    Rig rig = moving_rig();
    corrupt(rig);
    const StepResult r = rig.tick();
    EXPECT_EQ(r.status, StepStatus::rejected_non_finite) << static_cast<int>(field);
    EXPECT_EQ(r.fault.field, field);
  };
  check([](Rig& r) { r.hand(Side::left).touchpad.y = kNaN; }, InputField::touchpad_left);
  check([](Rig& r) { r.robot.torso = kNaN; }, InputField::torso);
  check([](Rig& r) { r.robot.head_tilt = kInf; }, InputField::head_joints);
  check([](Rig& r) { r.arm(Side::right).q[6] = kNaN; }, InputField::arm_joints_right);
  check([](Rig& r) { r.arm(Side::left).fingers[1] = kNaN; }, InputField::fingers_left);
  check([](Rig& r) { r.robot.odometry.yaw = kNaN; }, InputField::odometry);
}

TEST(Reject, OutOfRangeMagnitude) {
  Rig rig = moving_rig();
  rig.hand(Side::left).X_O_C.p.x = 1e300;
  const StepResult r = rig.tick();
  EXPECT_EQ(r.status, StepStatus::rejected_out_of_range);
  EXPECT_EQ(r.fault.field, InputField::hand_pose_left);
}

TEST(Reject, TimeGoingBack) {
  Rig rig = moving_rig();
  const ControllerState before = rig.controller.state();
  rig.t = before.t_previous - 0.001;
  const StepResult r = rig.tick();
  EXPECT_EQ(r.status, StepStatus::rejected_time_went_back);
  EXPECT_EQ(r.fault.field, InputField::time);
  expect_safe_hold(r, before);
}

TEST(Reject, UntrackedDevicesAreNotChecked) {
  Rig rig = moving_rig();
  rig.input.headset.tracked = false;
  rig.input.headset.R_O_H = {kNaN, 0.0, 0.0, 0.0};
  rig.hand(Side::right).tracked = false;
  rig.hand(Side::right).X_O_C.p.x = kInf;
  EXPECT_EQ(rig.tick().status, StepStatus::ok);
}

TEST(Reject, NothingToHoldBeforeTheFirstAcceptedTick) {
  Rig rig;
  rig.robot.torso = kNaN;
  const StepResult r = rig.tick();
  EXPECT_EQ(r.status, StepStatus::rejected_non_finite);
  EXPECT_FALSE(r.commands.targets_valid);
}

TEST(Reject, ARejectedTickChangesNothingAfterwards) {
  Rig clean = moving_rig();
  Rig glitch = moving_rig();
  glitch.robot.head_pan = kNaN;
  static_cast<void>(glitch.tick());
  glitch.robot.head_pan = 0.0;
  clean.t = glitch.t;
  const StepResult a = clean.tick();
  const StepResult b = glitch.tick();
  EXPECT_EQ(a.explanation, b.explanation);
  EXPECT_EQ(clean.controller.state(), glitch.controller.state());
}

TEST(TimeStep, LongGapIsIntegratedAsTheMaximumAndReported) {
  Rig rig;
  rig.head_to(0.0, 0.40);
  static_cast<void>(rig.tick());
  rig.t += 5.0;
  const StepResult r = rig.tick();
  EXPECT_TRUE(r.explanation.dt_clamped);
  EXPECT_DOUBLE_EQ(r.explanation.dt, 0.1);
  EXPECT_NEAR(r.commands.torso.position, 0.15 + 0.007, 1e-12);
}

}  // namespace
}  // namespace bodyfollow::core::testing
