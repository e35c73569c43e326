// The controller's configuration: defaults valid, every problem reported, every field
// described with a unit, bounds and a doc string.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bodyfollow/core/controller.hpp"

namespace bodyfollow::core {
namespace {

TEST(ControllerConfig, DefaultsAreValid) {
  EXPECT_TRUE(config::validate(ControllerConfig{}).empty());
}

TEST(ControllerConfig, DefaultsAreThePapersAndTheBaselinesValues) {
  const ControllerConfig c;
  EXPECT_EQ(c.perception_coupling.activation_ratio, 0.5);  // lambda_theta
  EXPECT_EQ(c.head.pitch_offset, 0.52);                    // 30 deg
  EXPECT_EQ(c.torso.step, 0.05);
  EXPECT_EQ(c.torso.speed, 0.07);
  EXPECT_EQ(c.base.translation_speed_fast, 0.10);
  EXPECT_EQ(c.base.translation_speed_slow, 0.03);
  EXPECT_EQ(c.base.rotation_speed_fast, 0.31);
  EXPECT_EQ(c.base.rotation_speed_slow, 0.11);
  EXPECT_EQ(c.manipulation_coupling.hysteresis, 0.0);
}

TEST(ControllerConfig, ReportsEveryProblemAtOnce) {
  ControllerConfig c;
  c.torso.speed = 0.2;                           // above the robot's 0.07 m/s
  c.manipulation_coupling.x_min = 0.7;           // above x_max
  c.head.pan_max = 2.0;                          // beyond the joint
  c.perception_coupling.tilt_hysteresis = 0.45;  // wider than half the eq. 2 gap, 0.425
  const std::vector<config::Problem> problems = config::validate(c);
  std::vector<std::string> paths;
  for (const config::Problem& p : problems) paths.push_back(p.path);
  EXPECT_EQ(paths,
            (std::vector<std::string>{"head.pan_max", "torso.speed", "manipulation_coupling.x_min",
                                      "perception_coupling.tilt_hysteresis"}));
}

TEST(ControllerConfig, ControllerRefusesAnInvalidConfigurationListingTheProblems) {
  ControllerConfig c;
  c.torso.min_position = 0.3;
  c.torso.max_position = 0.2;
  try {
    Controller controller(c);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("torso.min_position"), std::string::npos) << e.what();
  }
}

// Collects each described field: every number has a unit or is dimensionless by design,
// bounds that contain its default, and a doc string.
struct FieldCollector {
  std::string prefix;
  std::vector<std::string> names;
  std::vector<std::string> problems;

  void number(std::string_view name, double& value, std::string_view, double min, double max,
              std::string_view doc) {
    add(name, doc);
    if (!(min <= value && value <= max)) problems.push_back(prefix + std::string(name));
  }
  template <class E>
  void choice(std::string_view name, E&, std::span<const std::string_view>, std::string_view doc) {
    add(name, doc);
  }
  void flag(std::string_view name, bool&, std::string_view doc) { add(name, doc); }
  template <std::size_t N>
  void numbers(std::string_view name, std::array<double, N>&, std::string_view, double, double,
               std::string_view doc) {
    add(name, doc);
  }
  template <class S>
  void section(std::string_view name, S& sub, std::string_view doc) {
    add(name, doc);
    FieldCollector inner{prefix + std::string(name) + ".", {}, {}};
    sub.describe(inner);
    names.insert(names.end(), inner.names.begin(), inner.names.end());
    problems.insert(problems.end(), inner.problems.begin(), inner.problems.end());
  }
  void add(std::string_view name, std::string_view doc) {
    names.push_back(prefix + std::string(name));
    if (doc.size() < 10) problems.push_back(prefix + std::string(name) + ": no doc");
  }
};

TEST(ControllerConfig, EveryFieldIsDescribed) {
  ControllerConfig c;
  FieldCollector fields;
  c.describe(fields);
  EXPECT_TRUE(fields.problems.empty()) << fields.problems.front();
  EXPECT_EQ(fields.names.size(), 9u + 7u + 6u + 4u + 4u + 2u + 4u + 8u + 4u + 3u);
}

}  // namespace
}  // namespace bodyfollow::core
