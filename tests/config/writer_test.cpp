// The YAML writer documents every key above it and writes values that read back.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "bodyfollow/config/yaml_writer.hpp"
#include "test_sections.hpp"

namespace bodyfollow::config::testing {
namespace {

using ::testing::HasSubstr;

TEST(ConfigWriter, EachKeyHasItsDocAndBoundsAbove) {
  const std::string yaml = to_yaml(TestRoot{});
  EXPECT_THAT(yaml, HasSubstr("  # Torso speed.\n  # number, m/s, 0.0 .. 0.07\n  speed: 0.05\n"));
  EXPECT_THAT(yaml, HasSubstr("  # How the rig moves.\n  # one of: walk, trot, gallop\n"
                              "  gait: trot\n"));
  EXPECT_THAT(yaml, HasSubstr("  # Whether the rig moves.\n  # true/false\n  enabled: true\n"));
  EXPECT_THAT(yaml, HasSubstr("  # Name of the rig.\n  # text, not empty\n  name: \"rig\"\n"));
  EXPECT_THAT(yaml, HasSubstr("      # Offset of the leaf, x y z.\n"
                              "      # 3 numbers, m, each -1.0 .. 1.0\n"
                              "      offset: [0.1, -0.2, 0.3]\n"));
  EXPECT_THAT(yaml, HasSubstr("# Loop rate.\n# integer, Hz, 10 .. 1000\nrate: 100\n"));
  EXPECT_THAT(yaml, HasSubstr("# The outer section.\na:\n"));
  EXPECT_THAT(yaml, HasSubstr("  # The middle section.\n  b:\n"));
}

struct Wordy {
  double x = 1.0;
  template <class V>
  void describe(V& v) {
    v.number("x", x, "", 0.0, 2.0,
             "A very long description that goes on and on, well past the width of one line, "
             "so that the writer has to break it into several comment lines at spaces.");
  }
};
struct WordyRoot {
  Wordy deep;
  template <class V>
  void describe(V& v) {
    v.section("deep", deep, "");
  }
};

TEST(ConfigWriter, LongDocsWrapWithinTheLineWidth) {
  std::istringstream lines(to_yaml(WordyRoot{}));
  int comment_lines = 0;
  for (std::string line; std::getline(lines, line);) {
    EXPECT_LE(line.size(), 100u) << line;
    if (line.starts_with("  # ")) ++comment_lines;
  }
  EXPECT_EQ(comment_lines, 3);  // two of doc, one of bounds
}

}  // namespace
}  // namespace bodyfollow::config::testing
