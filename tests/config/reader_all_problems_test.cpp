// The reader reports every problem of a file in one ConfigError, each with path and line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "bodyfollow/config/yaml_reader.hpp"
#include "test_helpers.hpp"
#include "test_sections.hpp"

namespace bodyfollow::config::testing {
namespace {

using ::testing::AllOf;
using ::testing::Field;
using ::testing::HasSubstr;
using ::testing::UnorderedElementsAre;

auto is_problem(const std::string& path, int line, const std::string& message_part) {
  return AllOf(Field(&Problem::path, path), Field(&Problem::line, line),
               Field(&Problem::message, HasSubstr(message_part)));
}

TEST(ConfigReader, ReadsEveryFieldKind) {
  const TestRoot cfg = parse<TestRoot>(kValidYaml);
  EXPECT_EQ(cfg.a.speed, 0.06);
  EXPECT_FALSE(cfg.a.enabled);
  EXPECT_EQ(cfg.a.gait, Gait::gallop);
  EXPECT_EQ(cfg.a.name, "test rig");
  EXPECT_EQ(cfg.a.min_reach, 0.3);
  EXPECT_EQ(cfg.a.max_reach, 1.5);
  EXPECT_EQ(cfg.a.b.c.gain, 0.25);
  EXPECT_EQ(cfg.a.b.c.offset, (std::array<double, 3>{0.5, -0.5, 1.0}));
  EXPECT_EQ(cfg.a.b.steps, 42);
  EXPECT_EQ(cfg.rate, 250);
}

TEST(ConfigReader, UnknownMissingAndOutOfBoundsAreReportedTogether) {
  std::string yaml = with(std::string(kValidYaml), "  speed: 0.06\n", "  speed: 0.5\n");
  yaml = with(yaml, "  enabled: false\n", "");
  yaml = with(yaml, "    steps: 42\n", "    steps: 42\n    colour: red\n");

  std::string what;
  std::vector<Problem> problems;
  try {
    (void)parse<TestRoot>(yaml, "rig.yaml");
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    what = e.what();
    problems = e.problems();
    EXPECT_EQ(e.source(), "rig.yaml");
  }

  const int speed_line = line_of(yaml, "speed:");
  const int section_a_line = line_of(yaml, "a:");  // a missing key is reported at its section
  const int colour_line = line_of(yaml, "colour:");
  EXPECT_THAT(problems,
              UnorderedElementsAre(
                  is_problem("a.speed", speed_line, "0.5 m/s is above the maximum 0.07 m/s"),
                  is_problem("a.enabled", section_a_line, "missing key (expected true or false)"),
                  is_problem("a.b.colour", colour_line, "unknown key")));

  // what() lists each problem as file:line: key.path: message.
  EXPECT_THAT(what, HasSubstr("3 problems in rig.yaml"));
  EXPECT_THAT(what, HasSubstr("rig.yaml:" + std::to_string(speed_line) +
                              ": a.speed: 0.5 m/s is above the maximum 0.07 m/s"));
  EXPECT_THAT(what,
              HasSubstr("rig.yaml:" + std::to_string(section_a_line) + ": a.enabled: missing key"));
  EXPECT_THAT(what,
              HasSubstr("rig.yaml:" + std::to_string(colour_line) + ": a.b.colour: unknown key"));
}

TEST(ConfigReader, ProblemsAreListedInFileOrder) {
  std::string yaml = with(std::string(kValidYaml), "rate: 250", "rate: 5");
  yaml = with(yaml, "      gain: 0.25", "      gain: 7");
  yaml = with(yaml, "  speed: 0.06", "  speed: -1");
  const auto problems = problems_of<TestRoot>(yaml);
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_EQ(problems[0].path, "a.speed");
  EXPECT_EQ(problems[1].path, "a.b.c.gain");
  EXPECT_EQ(problems[2].path, "rate");
}

TEST(ConfigReader, CrossFieldRuleIsReportedWithBoundProblems) {
  std::string yaml = with(std::string(kValidYaml), "  max_reach: 1.5", "  max_reach: 0.1");
  yaml = with(yaml, "rate: 250", "rate: 5000");
  EXPECT_THAT(
      problems_of<TestRoot>(yaml),
      UnorderedElementsAre(
          is_problem("a.max_reach", line_of(yaml, "max_reach:"), "must be above min_reach (0.3 m)"),
          is_problem("rate", line_of(yaml, "rate:"), "5000 Hz is above the maximum 1000 Hz")));
}

TEST(ConfigReader, NestedPathsNameEverySection) {
  std::string yaml = with(std::string(kValidYaml), "      gain: 0.25\n", "      gain: 1.5\n");
  yaml = with(yaml, "      offset: [0.5, -0.5, 1.0]\n",
              "      offset: [0.5, -0.5, 1.0]\n      extra: 1\n");
  EXPECT_THAT(problems_of<TestRoot>(yaml),
              UnorderedElementsAre(
                  is_problem("a.b.c.gain", line_of(yaml, "gain:"), "1.5 is above the maximum 1"),
                  is_problem("a.b.c.extra", line_of(yaml, "extra:"), "unknown key")));
}

TEST(ConfigReader, MissingSectionIsOneProblemNamingItsKeys) {
  const std::string yaml = with(std::string(kValidYaml),
                                "  b:\n    c:\n      gain: 0.25\n      offset: [0.5, -0.5, 1.0]\n"
                                "    steps: 42\n",
                                "");
  EXPECT_THAT(problems_of<TestRoot>(yaml),
              UnorderedElementsAre(
                  is_problem("a.b", 1, "missing key (expected a section with keys: c, steps)")));
}

TEST(ConfigReader, SectionThatIsNotAMappingIsATypeError) {
  const std::string bad =
      with(std::string(kValidYaml), "    c:\n      gain: 0.25\n      offset: [0.5, -0.5, 1.0]\n",
           "    c: 3\n");
  EXPECT_THAT(
      problems_of<TestRoot>(bad),
      UnorderedElementsAre(is_problem("a.b.c", line_of(bad, "c: 3"),
                                      "expected a section with keys: gain, offset, got \"3\"")));
}

TEST(ConfigReader, UnknownKeyNearAKnownOneSuggestsIt) {
  const std::string yaml = with(std::string(kValidYaml), "rate: 250", "rate: 250\nrat: 3");
  EXPECT_THAT(problems_of<TestRoot>(yaml),
              UnorderedElementsAre(is_problem("rat", line_of(yaml, "rat:"),
                                              "unknown key (did you mean \"rate\"?)")));
}

TEST(ConfigReader, UnknownKeyFarFromAnyListsTheValidKeys) {
  const std::string yaml = with(std::string(kValidYaml), "rate: 250", "rate: 250\nzzzzzz: 3");
  EXPECT_THAT(problems_of<TestRoot>(yaml),
              UnorderedElementsAre(is_problem("zzzzzz", line_of(yaml, "zzzzzz:"),
                                              "unknown key (keys here: a, rate)")));
}

TEST(ConfigReader, DuplicateKeyIsReported) {
  const std::string yaml = with(std::string(kValidYaml), "rate: 250", "rate: 250\nrate: 300");
  EXPECT_THAT(
      problems_of<TestRoot>(yaml),
      UnorderedElementsAre(is_problem("rate", line_of(yaml, "rate: 300"),
                                      "duplicate key (first given on line " +
                                          std::to_string(line_of(yaml, "rate: 250")) + ")")));
}

TEST(ConfigReader, SyntaxErrorHasItsLine) {
  const std::string yaml = with(std::string(kValidYaml), "[0.5, -0.5, 1.0]", "[0.5, -0.5, 1.0");
  const auto problems = problems_of<TestRoot>(yaml);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].path, "");
  EXPECT_GT(problems[0].line, 0);
  EXPECT_THAT(problems[0].message, HasSubstr("YAML syntax error"));
}

TEST(ConfigReader, EmptyFileIsOneProblem) {
  EXPECT_THAT(problems_of<TestRoot>("# only a comment\n"),
              UnorderedElementsAre(
                  is_problem("", 1, "the file is empty; expected a mapping with keys: a, rate")));
}

TEST(ConfigReader, MoreThanOneDocumentIsReported) {
  const std::string yaml = std::string(kValidYaml) + "---\nrate: 3\n";
  EXPECT_THAT(problems_of<TestRoot>(yaml),
              UnorderedElementsAre(Field(&Problem::message, HasSubstr("2 YAML documents"))));
}

TEST(ConfigReader, LoadOfAMissingFileNamesIt) {
  try {
    (void)load<TestRoot>("/nonexistent/rig.yaml");
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.source(), "/nonexistent/rig.yaml");
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/rig.yaml: cannot open the file"));
  }
}

}  // namespace
}  // namespace bodyfollow::config::testing
