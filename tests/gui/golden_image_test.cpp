// Golden images of the defined example states (tolerant comparison).
//
// The goldens are tests/gui/golden/<state>.png. After an intended change of the drawing,
// regenerate them and look at each one before committing:
//   BODYFOLLOW_REGENERATE_GOLDEN=1 build/tests/gui/gui_tests --gtest_filter='GoldenImage.*'
// A pixel differs when any channel is off by more than kChannelTolerance; a state fails when
// more than kMaxDifferingFraction of its pixels differ. The tolerance absorbs antialiasing
// and font-hinting differences between Cairo/FreeType builds (text is a few percent of
// the frame, so a different font would fail and needs regenerated goldens, as it should).
#include <cairo.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <ostream>
#include <string>

#include "bodyfollow/gui/display_renderer.hpp"
#include "bodyfollow/gui/example_states.hpp"
#include "display_fixture.hpp"

namespace bodyfollow::gui {

namespace {

constexpr int kChannelTolerance = 24;
constexpr double kMaxDifferingFraction = 0.002;

std::filesystem::path golden_path(std::string_view state) {
  return std::filesystem::path(BODYFOLLOW_SOURCE_DIR) / "tests/gui/golden" /
         (std::string(state) + ".png");
}

bool regenerate() {
  const char* env = std::getenv("BODYFOLLOW_REGENERATE_GOLDEN");
  return env != nullptr && std::string(env) == "1";
}

struct Difference {
  long differing = 0;
  long total = 0;
  int worst = 0;
};

Difference compare(const FrameView& frame, cairo_surface_t* golden) {
  Difference d;
  const std::uint8_t* g = cairo_image_surface_get_data(golden);
  const int g_stride = cairo_image_surface_get_stride(golden);
  for (int y = 0; y < frame.height; ++y) {
    for (int x = 0; x < frame.width; ++x) {
      const std::uint8_t* a = frame.bgrx + static_cast<std::ptrdiff_t>(y) * frame.stride + x * 4;
      const std::uint8_t* b = g + static_cast<std::ptrdiff_t>(y) * g_stride + x * 4;
      int off = 0;
      for (int c = 0; c < 3; ++c) off = std::max(off, std::abs(int{a[c]} - int{b[c]}));
      d.worst = std::max(d.worst, off);
      if (off > kChannelTolerance) ++d.differing;
      ++d.total;
    }
  }
  return d;
}

// One test over all states (one process: ctest runs every test in its own, twice in CI).
TEST(GoldenImage, EveryExampleStateMatchesItsCommittedPng) {
  DisplayRenderer renderer;
  for (std::size_t i = 0; i < kExampleStateNames.size(); ++i) {
    const auto state = static_cast<ExampleState>(i);
    const std::string_view name = kExampleStateNames[i];
    SCOPED_TRACE(std::string(name));
    const FrameView frame = renderer.render(example_snapshot(state, testing::marker_kinematics()));
    const auto path = golden_path(name);
    if (regenerate()) {
      renderer.write_png(path);
      std::printf("regenerated %s: look at it before committing\n", path.c_str());
      continue;
    }
    ASSERT_TRUE(std::filesystem::exists(path))
        << path << " is missing; run with BODYFOLLOW_REGENERATE_GOLDEN=1 to create it";
    cairo_surface_t* golden = cairo_image_surface_create_from_png(path.c_str());
    ASSERT_EQ(cairo_surface_status(golden), CAIRO_STATUS_SUCCESS) << path;
    ASSERT_EQ(cairo_image_surface_get_width(golden), frame.width);
    ASSERT_EQ(cairo_image_surface_get_height(golden), frame.height);
    cairo_surface_flush(golden);
    const Difference d = compare(frame, golden);
    cairo_surface_destroy(golden);
    const double fraction = static_cast<double>(d.differing) / static_cast<double>(d.total);
    EXPECT_LE(fraction, kMaxDifferingFraction)
        << name << ": " << d.differing << " of " << d.total << " pixels differ by more than "
        << kChannelTolerance << " (worst " << d.worst << "); if intended, regenerate (see top)";
  }
}

}  // namespace
}  // namespace bodyfollow::gui
