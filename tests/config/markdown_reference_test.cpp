// The reference generator writes one table per section with every column filled.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "bodyfollow/config/markdown_reference.hpp"
#include "test_sections.hpp"

namespace bodyfollow::config::testing {
namespace {

using ::testing::HasSubstr;

TEST(ConfigMarkdown, OneTablePerSectionWithFullPaths) {
  const std::string md = markdown_reference(TestRoot{});
  EXPECT_THAT(md,
              HasSubstr("## Top level\n\n| key | type | unit | default | bounds | description |\n"
                        "|---|---|---|---|---|---|\n"
                        "| `rate` | integer | Hz | `100` | 10 .. 1000 | Loop rate. |\n"));
  EXPECT_THAT(md, HasSubstr("## `a`\n\nThe outer section.\n\n| key |"));
  EXPECT_THAT(md,
              HasSubstr("| `a.speed` | number | m/s | `0.05` | 0.0 .. 0.07 | Torso speed. |\n"));
  EXPECT_THAT(md, HasSubstr("| `a.gait` | choice |  | `trot` | one of: walk, trot, gallop | How "
                            "the rig moves. |\n"));
  EXPECT_THAT(md, HasSubstr("| `a.name` | text |  | `\"rig\"` | not empty | Name of the rig. |\n"));
  EXPECT_THAT(md, HasSubstr("## `a.b`\n\nThe middle section.\n\n"));
  EXPECT_THAT(md, HasSubstr("## `a.b.c`\n\nThe innermost section.\n\n"));
  EXPECT_THAT(md, HasSubstr("| `a.b.c.offset` | 3 numbers | m | `[0.1, -0.2, 0.3]` | each -1.0 .. "
                            "1.0 | Offset of the leaf, x y z. |\n"));
}

struct Piped {
  double x = 1.0;
  template <class V>
  void describe(V& v) {
    v.number("x", x, "", 0.0, 2.0, "either a | b");
  }
};

TEST(ConfigMarkdown, PipesInTextDoNotBreakTheTable) {
  EXPECT_THAT(markdown_reference(Piped{}), HasSubstr("| either a \\| b |"));
}

}  // namespace
}  // namespace bodyfollow::config::testing
