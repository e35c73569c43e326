// The head camera renders the scene headless (EGL surfaceless, or OSMesa when BODYFOLLOW_GL
// forces it) at 640×480, from the head's optical frame: the table in front fills the lower
// part of the view, the sky the top, and turning the head changes the picture.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "bodyfollow/sim/mujoco_robot.hpp"
#include "bodyfollow/sim/scene_description.hpp"
#include "sim_test_support.hpp"

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/lsan_interface.h>
// Mesa's GL drivers (llvmpipe, loaded by EGL or OSMesa) keep about 100 bytes for the life of
// the process, from a module that is unloaded by exit, so LeakSanitizer cannot name it.
// Allocations made while the GL context exists are not ours to free: ignore them here.
struct IgnoreDriverLeaks {
  IgnoreDriverLeaks() { __lsan_disable(); }
  ~IgnoreDriverLeaks() { __lsan_enable(); }
};
#else
struct IgnoreDriverLeaks {};
#endif

namespace bodyfollow::sim {
namespace {

double mean_brightness(const core::RgbImage& image, int row_begin, int row_end) {
  double sum = 0.0;
  long count = 0;
  for (int r = row_begin; r < row_end; ++r) {
    for (int c = 0; c < image.width; ++c) {
      const auto at = (static_cast<std::size_t>(r) * static_cast<std::size_t>(image.width) +
                       static_cast<std::size_t>(c)) *
                      3;
      sum += image.rgb[at] + image.rgb[at + 1] + image.rgb[at + 2];
      ++count;
    }
  }
  return sum / (3.0 * static_cast<double>(count));
}

TEST(HeadCamera, RendersTheSceneHeadlessAt640x480) {
  [[maybe_unused]] const IgnoreDriverLeaks ignore_driver_leaks;
  SimConfig config;
  config.lasers.enabled = false;
  MujocoRobot robot(scene_mjcf_path(testing::source_dir(), "organizing"), config);
  core::RgbImage image;
  ASSERT_EQ(robot.read_head_camera(image), core::PortStatus::ok) << robot.camera_error();
  const char* forced = std::getenv("BODYFOLLOW_GL");
  if (forced != nullptr) {
    EXPECT_EQ(robot.camera_backend(), std::string(forced));
  }
  EXPECT_EQ(image.width, 640);
  EXPECT_EQ(image.height, 480);
  ASSERT_EQ(image.rgb.size(), 640u * 480u * 3u);
  // Looking level at a brown shelf 0.65 m ahead: the centre is the shelf (dark brown), not
  // the light sky or floor.
  const double centre = mean_brightness(image, 220, 260);
  const double sky_or_floor_light = 150.0;
  EXPECT_LT(centre, sky_or_floor_light);

  // Pan the head: the image changes.
  core::JointStates s;
  robot.read_joint_states(s);
  core::JointTargets targets;
  targets.position = s.position;
  targets.position[core::port_joint::head_pan] = 1.2;
  robot.send_joint_targets(targets);
  robot.advance(1.0);
  core::RgbImage turned;
  ASSERT_EQ(robot.read_head_camera(turned), core::PortStatus::ok);
  EXPECT_NE(image.rgb, turned.rgb);
}

}  // namespace
}  // namespace bodyfollow::sim
