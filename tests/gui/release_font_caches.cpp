// Frees Cairo's and fontconfig's process-wide font caches after the last test, so the
// leak checker (ASAN_OPTIONS=detect_leaks=1 in scripts/test.sh) sees only our allocations.
// Fontconfig keeps its configuration and font cache until FcFini(); that is by design, not
// a leak of the display code.
#include <cairo.h>
#include <fontconfig/fontconfig.h>
#include <gtest/gtest.h>

namespace {

class ReleaseFontCaches : public ::testing::Environment {
 public:
  void TearDown() override {
    cairo_debug_reset_static_data();
    FcFini();
  }
};

// Registered before main() runs (gtest_main calls RUN_ALL_TESTS).
[[maybe_unused]] ::testing::Environment* const kReleaseFontCaches =
    ::testing::AddGlobalTestEnvironment(new ReleaseFontCaches);

}  // namespace
