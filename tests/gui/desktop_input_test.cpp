// The desktop operator's key mapping: a scripted key sequence gives the OperatorInput a
// headset and controllers would (the SDL window itself: desktop_operator_xvfb_test.cpp).
#include <gtest/gtest.h>

#include <cmath>

#include "allocation_counter.hpp"
#include "bodyfollow/gui/desktop_input.hpp"

namespace bodyfollow::gui {
namespace {

using core::Side;

TEST(DesktopInput, HeldKeysMoveOnlyTheSelectedControllerAtTheConfiguredSpeed) {
  DesktopInput desktop;
  const core::Vec3 left0 = desktop.hand_position(Side::left);
  const core::Vec3 right0 = desktop.hand_position(Side::right);
  DesktopKeys keys;
  keys.hand = Side::right;
  keys.forward = true;  // W for 1 s
  core::OperatorInput in;
  for (int i = 0; i < 100; ++i) in = desktop.step(keys, 0.01);
  keys.forward = false;
  keys.left = true;  // then A for 0.4 s
  keys.up = true;    // and R at the same time
  for (int i = 0; i < 40; ++i) in = desktop.step(keys, 0.01);

  const core::Vec3 r = in.hands[core::index(Side::right)].X_O_C.p;
  EXPECT_NEAR(r.x - right0.x, 0.25, 1e-9);
  EXPECT_NEAR(r.y - right0.y, 0.10, 1e-9);
  EXPECT_NEAR(r.z - right0.z, 0.10, 1e-9);
  EXPECT_EQ(in.hands[core::index(Side::left)].X_O_C.p, left0);
  EXPECT_TRUE(in.hands[0].tracked && in.hands[1].tracked && in.headset.tracked);
}

TEST(DesktopInput, RotationKeysTurnOnlyTheSelectedControllerAboutItsOwnAxes) {
  DesktopInput desktop;
  DesktopKeys keys;
  keys.hand = Side::left;
  keys.yaw_left = true;  // J for 1 s at 0.8 rad/s: +0.8 rad about z
  core::OperatorInput in;
  for (int i = 0; i < 100; ++i) in = desktop.step(keys, 0.01);
  const core::Quat q = in.hands[core::index(Side::left)].X_O_C.q;
  EXPECT_NEAR(q.w, std::cos(0.4), 1e-9);
  EXPECT_NEAR(q.z, std::sin(0.4), 1e-9);
  EXPECT_NEAR(q.x, 0.0, 1e-12);
  EXPECT_NEAR(q.y, 0.0, 1e-12);
  EXPECT_EQ(in.hands[core::index(Side::right)].X_O_C.q, core::Quat{});
  // Then I (pitch up) for 0.5 s: about the turned controller's own -y axis, so the pointing
  // axis rises (its z component grows) while staying turned left.
  keys.yaw_left = false;
  keys.pitch_up = true;
  for (int i = 0; i < 50; ++i) in = desktop.step(keys, 0.01);
  const core::Quat p = in.hands[core::index(Side::left)].X_O_C.q;
  const double x_axis_z = 2.0 * (p.x * p.z - p.w * p.y);
  const double x_axis_y = 2.0 * (p.x * p.y + p.w * p.z);
  EXPECT_NEAR(x_axis_z, std::sin(0.4), 1e-9);
  EXPECT_GT(x_axis_y, 0.5);
  EXPECT_NEAR(p.w * p.w + p.x * p.x + p.y * p.y + p.z * p.z, 1.0, 1e-12);
}

TEST(DesktopInput, ButtonsAndTouchpadGoToTheSelectedController) {
  DesktopInput desktop;
  DesktopKeys keys;
  keys.hand = Side::left;
  keys.grip = true;
  keys.pad_up = true;
  keys.pad_right = true;
  const core::OperatorInput in = desktop.step(keys, 0.01);
  const core::HandController& left = in.hands[core::index(Side::left)];
  const core::HandController& right = in.hands[core::index(Side::right)];
  EXPECT_TRUE(left.grip);
  EXPECT_FALSE(left.menu);
  EXPECT_EQ(left.touchpad, (core::Touchpad{1.0, 1.0, true}));
  EXPECT_FALSE(right.grip);
  EXPECT_FALSE(right.touchpad.pressed);
  // Released: nothing pressed.
  const core::OperatorInput idle = desktop.step(DesktopKeys{.hand = Side::left}, 0.01);
  EXPECT_FALSE(idle.hands[0].grip);
  EXPECT_FALSE(idle.hands[0].touchpad.pressed);
}

TEST(DesktopInput, MouseLookTurnsTheVirtualHeadsetAndClampsPitch) {
  DesktopInput desktop;
  DesktopKeys keys;
  keys.look_yaw = 0.3;
  core::OperatorInput in = desktop.step(keys, 0.01);
  // Pure yaw about +z: q = (cos 0.15, 0, 0, sin 0.15).
  EXPECT_NEAR(in.headset.R_O_H.w, std::cos(0.15), 1e-12);
  EXPECT_NEAR(in.headset.R_O_H.z, std::sin(0.15), 1e-12);
  EXPECT_NEAR(in.headset.R_O_H.y, 0.0, 1e-12);
  keys.look_yaw = 0.0;
  keys.look_pitch = 5.0;  // far past the limit
  in = desktop.step(keys, 0.01);
  EXPECT_DOUBLE_EQ(desktop.pitch(), 1.3);
  // Looking up: the headset's x axis points above the horizon, R x = (.., .., +sin 1.3).
  const core::Quat q = in.headset.R_O_H;
  const double x_axis_z = 2.0 * (q.x * q.z - q.w * q.y);
  EXPECT_NEAR(x_axis_z, std::sin(1.3), 1e-9);
}

TEST(DesktopInput, StepIsAllocationFree) {
  DesktopInput desktop;
  DesktopKeys keys;
  keys.forward = true;
  keys.look_yaw = 0.01;
  const bodyfollow::testing::AllocationScope scope;
  for (int i = 0; i < 1000; ++i) {
    keys.grip = !keys.grip;
    const core::OperatorInput in = desktop.step(keys, 0.002);
    EXPECT_EQ(in.hands[1].grip, keys.grip);
  }
  EXPECT_EQ(scope.allocations(), 0U);
}

}  // namespace
}  // namespace bodyfollow::gui
