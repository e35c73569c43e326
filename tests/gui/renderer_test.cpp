// What the display shows, checked at the pixels of the things drawn: marker colours and
// alerts, base mode colour, layout sizes and validation.
#include <gtest/gtest.h>

#include <cmath>

#include "bodyfollow/core/config_schema.hpp"
#include "bodyfollow/gui/display_renderer.hpp"
#include "bodyfollow/gui/example_states.hpp"
#include "display_fixture.hpp"

namespace bodyfollow::gui {
namespace {

struct Rgb {
  int r, g, b;
};
Rgb at(const FrameView& f, Pixel p) {
  const int x = static_cast<int>(p.x), y = static_cast<int>(p.y);
  return {f.red(x, y), f.green(x, y), f.blue(x, y)};
}
bool is_red(Rgb c) {
  return c.r > 200 && c.g < 80 && c.b < 80;
}
bool is_blue(Rgb c) {
  return c.b > 200 && c.r < 100;
}
bool is_orange(Rgb c) {
  return c.r > 200 && c.g > 100 && c.g < 180 && c.b < 60;
}
bool is_green(Rgb c) {
  return c.g > 150 && c.r < 100 && c.b < 120;
}
bool is_gray(Rgb c) {
  return std::abs(c.r - c.g) < 12 && std::abs(c.g - c.b) < 12 && c.r > 100;
}

DisplaySnapshot state(ExampleState s) {
  return example_snapshot(s, testing::marker_kinematics());
}

TEST(DisplayRenderer, ElbowNearAnObstacleIsRedInBothViewsAndTheOtherStaysBlue) {
  DisplayRenderer renderer;
  const DisplaySnapshot s = state(ExampleState::elbow_alert);
  ASSERT_TRUE(s.arm(Side::left).elbow_near_obstacle);
  const FrameView f = renderer.render(s);
  const ViewGeometry& g = renderer.geometry();
  const Point3 left = s.arm(Side::left).markers.p_B_elbow;
  EXPECT_TRUE(is_red(at(f, g.back(left.y, left.z))));
  EXPECT_TRUE(is_red(at(f, g.top(left.x, left.y))));
  // With the alert cleared the same elbow is blue.
  DisplaySnapshot calm = s;
  calm.arm(Side::left).elbow_near_obstacle = false;
  const FrameView f2 = renderer.render(calm);
  EXPECT_TRUE(is_blue(at(f2, g.back(left.y, left.z))));
  EXPECT_TRUE(is_blue(at(f2, g.top(left.x, left.y))));
}

TEST(DisplayRenderer, EndEffectorBlockTurnsTheWristRedAndOnlyThatWrist) {
  DisplayRenderer renderer;
  const DisplaySnapshot s = state(ExampleState::end_effector_block);
  const FrameView f = renderer.render(s);
  const ViewGeometry& g = renderer.geometry();
  const Point3 right = s.arm(Side::right).markers.p_B_wrist;
  const Point3 left = s.arm(Side::left).markers.p_B_wrist;
  EXPECT_TRUE(is_red(at(f, g.back(right.y, right.z))));
  EXPECT_TRUE(is_red(at(f, g.top(right.x, right.y))));
  EXPECT_TRUE(is_orange(at(f, g.top(left.x, left.y))));
  // Torso links: the upper body in the back view, just below the torso top.
  EXPECT_TRUE(is_red(at(f, g.back(0.0, s.torso.top_z - 0.05))));
}

TEST(DisplayRenderer, BaseIsGreenInFastModeAndGrayInSlowMode) {
  DisplayRenderer renderer;
  const ViewGeometry& g = renderer.geometry();
  // A point of the base outside the torso and the arms: its rear left corner.
  const Pixel corner = g.top(-0.27, 0.24);
  EXPECT_TRUE(is_green(at(renderer.render(state(ExampleState::baseline_touchpad)), corner)));
  EXPECT_TRUE(is_gray(at(renderer.render(state(ExampleState::slow_near_table)), corner)));
}

TEST(DisplayRenderer, TouchpadTorsoInputDrawsRedArrowsBesideTheUpperBody) {
  DisplayRenderer renderer;
  const ViewGeometry& g = renderer.geometry();
  DisplaySnapshot s = state(ExampleState::baseline_touchpad);
  ASSERT_EQ(s.torso.input, +1);
  const Pixel shaft = g.back(-(0.17 + 0.14), s.torso.top_z - 0.21);
  EXPECT_TRUE(is_red(at(renderer.render(s), shaft)));
  s.torso.input = 0;
  EXPECT_FALSE(is_red(at(renderer.render(s), shaft)));
}

TEST(DisplayRenderer, TooCloseSectorIsRedOnTheMiniMap) {
  DisplayRenderer renderer;
  const ViewGeometry& g = renderer.geometry();
  const DisplaySnapshot s = state(ExampleState::slow_near_table);
  ASSERT_LT(s.surroundings.sector_distance[0], 0.55);
  const double d = s.surroundings.sector_distance[0];
  // On the arc drawn at the obstacle distance, 20 degrees left of straight ahead.
  const Pixel arc = g.top(d * std::cos(0.35), d * std::sin(0.35));
  EXPECT_TRUE(is_red(at(renderer.render(s), arc)));
}

TEST(DisplayRenderer, EmptyCameraGivesANeutralBackground) {
  DisplayRenderer renderer;
  DisplaySnapshot s = state(ExampleState::baseline_touchpad);
  s.camera = {};
  const FrameView f = renderer.render(s);
  const Rgb c = at(f, {640, 300});  // the middle of the frame, no panel there
  EXPECT_TRUE(is_gray(Rgb{c.r + 60, c.g + 60, c.b + 60}));
  EXPECT_LT(c.r, 90);
}

TEST(DisplayRenderer, CameraOfTheFrameSizeIsCopiedThrough) {
  DisplayRenderer renderer;
  DisplaySnapshot s = state(ExampleState::baseline_touchpad);
  s.camera = synthetic_camera_image(1280, 720);
  const FrameView f = renderer.render(s);
  const std::size_t i = (300U * 1280U + 640U) * 3U;
  EXPECT_EQ(f.red(640, 300), s.camera.rgb[i]);
  EXPECT_EQ(f.green(640, 300), s.camera.rgb[i + 1]);
  EXPECT_EQ(f.blue(640, 300), s.camera.rgb[i + 2]);
}

TEST(DisplayLayout, DefaultsAreValidAndTheHeadsetEyeRendersItsSize) {
  EXPECT_TRUE(config::validate(DisplayLayout{}).empty());
  const DisplayLayout eye = DisplayLayout::headset_eye();
  EXPECT_TRUE(config::validate(eye).empty());
  DisplayRenderer renderer(eye);
  const FrameView f = renderer.render(state(ExampleState::coupled_boundary));
  EXPECT_EQ(f.width, eye.width);
  EXPECT_EQ(f.height, eye.height);
  // The views stay inside the frame.
  const ViewGeometry& g = renderer.geometry();
  EXPECT_LE(g.top_view.y + g.top_view.h, eye.height);
  EXPECT_GE(g.back_view.x, 0.0);
}

TEST(DisplayLayout, InvalidLayoutIsRejectedWithEveryProblem) {
  DisplayLayout bad;
  bad.width = 10;
  bad.minimap_near_ring = 2.0;  // above the outer ring
  const auto problems = config::validate(bad, "display");
  ASSERT_EQ(problems.size(), 2U);  // the width bound and the ring order
  EXPECT_EQ(problems[0].path, "display.width");
  EXPECT_EQ(problems[1].path, "display.minimap_near_ring");
  EXPECT_THROW(DisplayRenderer{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace bodyfollow::gui
