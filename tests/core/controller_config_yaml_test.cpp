// The controller's configuration through the application's strict YAML loader and writer:
// what `describe()` lists is what a file holds, and it comes back unchanged.
#include <gtest/gtest.h>

#include "bodyfollow/config/config_error.hpp"
#include "bodyfollow/config/yaml_reader.hpp"
#include "bodyfollow/config/yaml_writer.hpp"
#include "bodyfollow/core/controller_config.hpp"

namespace bodyfollow::core {
namespace {

TEST(ControllerConfigYaml, DefaultsRoundTrip) {
  const ControllerConfig defaults;
  const std::string yaml = config::to_yaml(defaults);
  EXPECT_EQ(config::parse<ControllerConfig>(yaml), defaults) << yaml;
}

TEST(ControllerConfigYaml, ChangedValuesRoundTrip) {
  ControllerConfig c;
  c.modes.base_sideways = ChannelMode::both;
  c.manipulation_coupling.signal = ArmSignal::measured;
  c.manipulation_coupling.x_max = 0.55;
  c.arms.follow_rotation = false;
  c.arms.home[3] = 1.2;
  EXPECT_EQ(config::parse<ControllerConfig>(config::to_yaml(c)), c);
}

TEST(ControllerConfigYaml, OutOfBoundsValueIsReportedWithItsPath) {
  ControllerConfig c;
  std::string yaml = config::to_yaml(c);
  const std::string key = "speed: 0.07";
  const std::size_t at = yaml.find(key);
  ASSERT_NE(at, std::string::npos) << yaml;
  yaml.replace(at, key.size(), "speed: 0.5");
  try {
    static_cast<void>(config::parse<ControllerConfig>(yaml));
    FAIL() << "expected a ConfigError";
  } catch (const config::ConfigError& e) {
    ASSERT_FALSE(e.problems().empty());
    EXPECT_EQ(e.problems().front().path, "torso.speed");
  }
}

}  // namespace
}  // namespace bodyfollow::core
