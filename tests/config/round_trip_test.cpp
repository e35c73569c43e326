// What the writer writes loads back to identical values: the defaults, and arbitrary values.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <limits>

#include "bodyfollow/config/app_config.hpp"
#include "bodyfollow/config/schema.hpp"
#include "bodyfollow/config/yaml_reader.hpp"
#include "bodyfollow/config/yaml_writer.hpp"
#include "test_sections.hpp"

namespace bodyfollow::config::testing {
namespace {

TEST(ConfigRoundTrip, TestDefaultsLoadBackIdentical) {
  const TestRoot defaults;
  const TestRoot loaded = parse<TestRoot>(to_yaml(defaults), "written.yaml");
  EXPECT_TRUE(differences(defaults, loaded).empty());
}

TEST(ConfigRoundTrip, AppDefaultsLoadBackIdentical) {
  const AppConfig defaults;
  const AppConfig loaded = parse<AppConfig>(to_yaml(defaults), "written.yaml");
  const auto diff = differences(defaults, loaded);
  EXPECT_TRUE(diff.empty()) << diff.front();
}

TEST(ConfigRoundTrip, ValuesOtherThanTheDefaultsLoadBackIdentical) {
  const TestRoot read = parse<TestRoot>(kValidYaml);
  EXPECT_FALSE(differences(read, TestRoot{}).empty());  // the comparison can see a change
  const TestRoot again = parse<TestRoot>(to_yaml(read));
  EXPECT_TRUE(differences(read, again).empty());
}

TEST(ConfigRoundTrip, DifferencesComparesNumbersExactly) {
  WideRoot a;
  WideRoot b;
  b.wide.x = std::nextafter(0.0, 1.0);
  EXPECT_EQ(differences(a, b).size(), 1u);
}

TEST(ConfigRoundTrip, DifferencesNamesTheField) {
  TestRoot changed;
  changed.a.b.c.offset[1] = 0.125;
  changed.a.name = "other";
  const auto diff = differences(TestRoot{}, changed);
  ASSERT_EQ(diff.size(), 2u);
  EXPECT_EQ(diff[0], "a.name: rig vs other");
  EXPECT_EQ(diff[1], "a.b.c.offset: 0.1, -0.2, 0.3 vs 0.1, 0.125, 0.3");
}

double finite_double(double x) {
  return std::isfinite(x) ? x : 0.0;
}

// Property: arbitrary finite doubles, integers across the whole type range, every enum value
// and arbitrary text (any bytes but NUL, which YAML cannot hold) survive YAML exactly.
RC_GTEST_PROP(ConfigRoundTrip, ArbitraryValuesLoadBackIdentical, ()) {
  WideRoot original;
  WideSection& w = original.wide;
  w.x = finite_double(*rc::gen::arbitrary<double>());
  for (double& x : w.xs) x = finite_double(*rc::gen::arbitrary<double>());
  w.n = *rc::gen::arbitrary<long long>();
  w.count = *rc::gen::arbitrary<unsigned>();
  w.flag = *rc::gen::arbitrary<bool>();
  w.gait = static_cast<Gait>(*rc::gen::inRange(0, 3));
  w.label = *rc::gen::nonEmpty(rc::gen::container<std::string>(
      rc::gen::suchThat(rc::gen::arbitrary<char>(), [](char c) { return c != '\0'; })));
  const std::string yaml = to_yaml(original);
  const WideRoot loaded = parse<WideRoot>(yaml);
  // Field by field, not only through differences(), which uses the same formatting code.
  RC_ASSERT(loaded.wide.x == w.x);
  RC_ASSERT(loaded.wide.xs == w.xs);
  RC_ASSERT(loaded.wide.n == w.n);
  RC_ASSERT(loaded.wide.count == w.count);
  RC_ASSERT(loaded.wide.flag == w.flag);
  RC_ASSERT(loaded.wide.gait == w.gait);
  RC_ASSERT(loaded.wide.label == w.label);
  RC_ASSERT(differences(original, loaded).empty());
}

TEST(ConfigRoundTrip, ExtremeDoublesAreExact) {
  WideRoot original;
  original.wide.xs = {std::numeric_limits<double>::min(), std::numeric_limits<double>::denorm_min(),
                      -0.0, 0.1 + 0.2};
  original.wide.x = kMaxDouble;
  const WideRoot loaded = parse<WideRoot>(to_yaml(original));
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(loaded.wide.xs[i], original.wide.xs[i]);
    EXPECT_EQ(std::signbit(loaded.wide.xs[i]), std::signbit(original.wide.xs[i]));
  }
  EXPECT_EQ(loaded.wide.x, kMaxDouble);
}

}  // namespace
}  // namespace bodyfollow::config::testing
