// The reader checks each value's type strictly and says what it expected and what it got.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "bodyfollow/config/yaml_reader.hpp"
#include "test_helpers.hpp"
#include "test_sections.hpp"

namespace bodyfollow::config::testing {
namespace {

using ::testing::HasSubstr;

// The single problem parse<TestRoot> reports after replacing `from` by `to` in kValidYaml.
Problem only_problem(std::string_view from, std::string_view to) {
  const std::string yaml = with(std::string(kValidYaml), from, to);
  const auto problems = problems_of<TestRoot>(yaml);
  EXPECT_EQ(problems.size(), 1u) << "for:\n" << yaml;
  if (problems.empty()) return {};
  EXPECT_EQ(problems[0].line, line_of(yaml, to.substr(0, to.find(':') + 1)));
  return problems[0];
}

TEST(ConfigReaderTypes, TextWhereANumberIsExpected) {
  const Problem p = only_problem("speed: 0.06", "speed: fast");
  EXPECT_EQ(p.path, "a.speed");
  EXPECT_EQ(p.message, "expected a number in m/s, 0.0 .. 0.07, got \"fast\"");
}

TEST(ConfigReaderTypes, QuotedNumberIsText) {
  const Problem p = only_problem("speed: 0.06", "speed: \"0.06\"");
  EXPECT_EQ(p.message, "expected a number in m/s, 0.0 .. 0.07, got the quoted text \"0.06\"");
}

TEST(ConfigReaderTypes, ListWhereANumberIsExpected) {
  const Problem p = only_problem("speed: 0.06", "speed: [1, 2]");
  EXPECT_EQ(p.message, "expected a number in m/s, 0.0 .. 0.07, got a list of 2 items");
}

TEST(ConfigReaderTypes, NoValueIsNotANumber) {
  const Problem p = only_problem("speed: 0.06", "speed:");
  EXPECT_EQ(p.message, "expected a number in m/s, 0.0 .. 0.07, got nothing");
}

TEST(ConfigReaderTypes, NumberSpellingsOfYaml12) {
  EXPECT_EQ(parse<TestRoot>(with(std::string(kValidYaml), "speed: 0.06", "speed: +6e-2")).a.speed,
            0.06);
  EXPECT_EQ(parse<TestRoot>(with(std::string(kValidYaml), "speed: 0.06", "speed: 0")).a.speed, 0.0);
  // .inf reads as a number, and validate() then rejects it.
  const Problem p = only_problem("speed: 0.06", "speed: .inf");
  EXPECT_EQ(p.message, "value is not finite");
  EXPECT_EQ(only_problem("speed: 0.06", "speed: inf").message,
            "expected a number in m/s, 0.0 .. 0.07, got \"inf\"");
}

TEST(ConfigReaderTypes, BadEnumNameListsTheValidNames) {
  const Problem p = only_problem("gait: gallop", "gait: canter");
  EXPECT_EQ(p.path, "a.gait");
  EXPECT_EQ(p.message, "unknown name \"canter\"; expected one of: walk, trot, gallop");
}

TEST(ConfigReaderTypes, EnumNamesAreCaseSensitive) {
  EXPECT_THAT(only_problem("gait: gallop", "gait: Gallop").message,
              HasSubstr("expected one of: walk, trot, gallop"));
}

TEST(ConfigReaderTypes, FlagIsTrueOrFalseOnly) {
  const Problem p = only_problem("enabled: false", "enabled: no");
  EXPECT_EQ(p.path, "a.enabled");
  EXPECT_EQ(p.message, "expected true or false, got \"no\"");
  EXPECT_TRUE(
      parse<TestRoot>(with(std::string(kValidYaml), "enabled: false", "enabled: True")).a.enabled);
}

TEST(ConfigReaderTypes, IntegerRejectsFractions) {
  const Problem p = only_problem("steps: 42", "steps: 4.5");
  EXPECT_EQ(p.path, "a.b.steps");
  EXPECT_EQ(p.message, "expected an integer, 1 .. 100, got \"4.5\"");
}

TEST(ConfigReaderTypes, IntegerWithUnitSaysSo) {
  EXPECT_EQ(only_problem("rate: 250", "rate: fast").message,
            "expected an integer in Hz, 10 .. 1000, got \"fast\"");
}

TEST(ConfigReaderTypes, IntegerIsDecimalEvenWithALeadingZero) {
  // yaml-cpp alone would read 010 as octal 8; YAML 1.2 reads it as decimal 10.
  EXPECT_EQ(parse<TestRoot>(with(std::string(kValidYaml), "steps: 42", "steps: 010")).a.b.steps,
            10);
  EXPECT_THAT(only_problem("steps: 42", "steps: 0x10").message, HasSubstr("expected an integer"));
}

TEST(ConfigReaderTypes, IntegerTooLargeForItsTypeIsABoundProblem) {
  EXPECT_EQ(only_problem("steps: 42", "steps: 99999999999999999999").message,
            "99999999999999999999 is above the maximum 100");
  EXPECT_EQ(only_problem("steps: 42", "steps: -5000000000").message,
            "-5000000000 is below the minimum 1");
}

TEST(ConfigReaderTypes, NumberListMustHaveItsLength) {
  const Problem p = only_problem("offset: [0.5, -0.5, 1.0]", "offset: [0.5, -0.5]");
  EXPECT_EQ(p.path, "a.b.c.offset");
  EXPECT_EQ(p.message,
            "expected a list of 3 numbers in m, each -1.0 .. 1.0, got a list of 2 items");
}

TEST(ConfigReaderTypes, NumberListReportsEachBadElement) {
  const std::string yaml =
      with(std::string(kValidYaml), "offset: [0.5, -0.5, 1.0]", "offset: [x, -0.5, 3.0]");
  const auto problems = problems_of<TestRoot>(yaml);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0].path, "a.b.c.offset[0]");
  EXPECT_EQ(problems[0].message, "expected a number, got \"x\"");
  EXPECT_EQ(problems[1].path, "a.b.c.offset[2]");
  EXPECT_EQ(problems[1].message, "3 m is above the maximum 1 m");
  EXPECT_EQ(problems[1].line, line_of(yaml, "offset:"));
}

TEST(ConfigReaderTypes, NumberListElementsOnTheirOwnLines) {
  const std::string yaml = with(std::string(kValidYaml), "offset: [0.5, -0.5, 1.0]",
                                "offset:\n        - 0.5\n        - -0.5\n        - 2.5");
  const auto problems = problems_of<TestRoot>(yaml);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].path, "a.b.c.offset[2]");
  EXPECT_EQ(problems[0].line, line_of(yaml, "- 2.5"));
}

TEST(ConfigReaderTypes, TextMustHaveAValue) {
  EXPECT_EQ(only_problem("name: \"test rig\"", "name:").message, "expected text, got nothing");
  EXPECT_EQ(only_problem("name: \"test rig\"", "name: \"\"").message, "must not be empty");
}

TEST(ConfigReaderTypes, TextKeepsEscapes) {
  const TestRoot cfg = parse<TestRoot>(
      with(std::string(kValidYaml), "name: \"test rig\"", R"(name: "tab\there \"q\" é")"));
  EXPECT_EQ(cfg.a.name, "tab\there \"q\" \xc3\xa9");
}

}  // namespace
}  // namespace bodyfollow::config::testing
