// The committed config/default.yaml and docs/configuration.md are exactly what the program
// generates from the defaults, so they can never drift from the code.
#include <gtest/gtest.h>

#include "bodyfollow/config/app_config.hpp"
#include "bodyfollow/config/markdown_reference.hpp"
#include "bodyfollow/config/yaml_reader.hpp"
#include "bodyfollow/config/yaml_writer.hpp"
#include "test_helpers.hpp"

namespace bodyfollow::config::testing {
namespace {

const std::string kSourceDir = BODYFOLLOW_SOURCE_DIR;

TEST(CommittedConfig, DefaultYamlLoadsToTheDefaults) {
  const AppConfig loaded = load<AppConfig>(kSourceDir + "/config/default.yaml");
  const auto diff = differences(AppConfig{}, loaded);
  EXPECT_TRUE(diff.empty()) << "config/default.yaml differs from AppConfig{} at " << diff.front();
}

TEST(CommittedConfig, DefaultYamlIsTheGeneratedFile) {
  EXPECT_EQ(read_file(kSourceDir + "/config/default.yaml"), to_yaml(AppConfig{}))
      << "config/default.yaml is out of date. Regenerate it from the source folder with:\n"
         "  <build>/apps/bodyfollow/bodyfollow config show --defaults > config/default.yaml";
}

TEST(CommittedConfig, ReferenceDocsAreTheGeneratedReference) {
  EXPECT_EQ(read_file(kSourceDir + "/docs/configuration.md"), markdown_reference(AppConfig{}))
      << "docs/configuration.md is out of date. Regenerate it from the source folder with:\n"
         "  <build>/apps/bodyfollow/bodyfollow config doc > docs/configuration.md";
}

TEST(AppConfigRules, RobotSectionBounds) {
  const std::string yaml = to_yaml(AppConfig{});
  std::string bad = with(yaml, "control_rate: 100", "control_rate: 5");
  bad = with(bad, "urdf: \"models/tiago_dual_omni/tiago_dual_omni.urdf\"", "urdf: \"\"");
  const auto problems = problems_of<AppConfig>(bad, "app.yaml");
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0].path, "robot.urdf");
  EXPECT_EQ(problems[0].message, "must not be empty");
  EXPECT_EQ(problems[1].path, "robot.control_rate");
  EXPECT_EQ(problems[1].message, "5 Hz is below the minimum 10 Hz");
}

}  // namespace
}  // namespace bodyfollow::config::testing
