// F-test, Student's, Welch's and paired t-tests and effect sizes against R (var.test, t.test)
// on the committed datasets; the reference values come from reference/make_reference.R.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "bodyfollow/stats/group_comparison.hpp"
#include "reference_values.hpp"

namespace bodyfollow::stats {
namespace {

using testing::DataFile;

void expect_t_matches(const TTest& t, const std::string& prefix) {
  EXPECT_MATCHES_R(t.t, prefix + ".statistic");
  EXPECT_MATCHES_R(t.df, prefix + ".df");
  EXPECT_MATCHES_R(t.p_value, prefix + ".p");
  EXPECT_MATCHES_R(t.ci_low, prefix + ".ci_low");
  EXPECT_MATCHES_R(t.ci_high, prefix + ".ci_high");
  EXPECT_MATCHES_R(t.mean_difference, prefix + ".estimate");
}

class TwoGroups : public ::testing::TestWithParam<const char*> {};

TEST_P(TwoGroups, FTestAndBothTTestsMatchR) {
  const std::string name = GetParam();
  const DataFile data(name + ".csv");
  const auto x = data.numbers_where("value", "condition", "baseline");
  const auto y = data.numbers_where("value", "condition", "coupled");

  const VarianceTest f = f_test(x, y);
  EXPECT_MATCHES_R(f.f, name + ".f.statistic");
  EXPECT_MATCHES_R(f.df_numerator, name + ".f.df_num");
  EXPECT_MATCHES_R(f.df_denominator, name + ".f.df_den");
  EXPECT_MATCHES_R(f.p_value, name + ".f.p");
  EXPECT_MATCHES_R(f.ratio_ci_low, name + ".f.ci_low");
  EXPECT_MATCHES_R(f.ratio_ci_high, name + ".f.ci_high");

  const TTest student = student_t_test(x, y);
  expect_t_matches(student, name + ".student");
  EXPECT_MATCHES_R(student.std_error, name + ".student.se");
  const TTest welch = welch_t_test(x, y);
  expect_t_matches(welch, name + ".welch");
  EXPECT_MATCHES_R(welch.std_error, name + ".welch.se");

  const GroupComparison c = compare_groups(x, y);
  EXPECT_MATCHES_R(c.cohen_d, name + ".cohen_d");
  EXPECT_MATCHES_R(c.hedges_g, name + ".hedges_g");
}

INSTANTIATE_TEST_SUITE_P(Golden, TwoGroups,
                         ::testing::Values("groups_equal_variance", "groups_unequal_variance"));

// The paper's rule: the F-test picks the t-test. Equal-variance data keep Student's test,
// unequal-variance data get Welch's, and the threshold moves the choice.
TEST(CompareGroups, FTestChoosesStudentOrWelch) {
  const DataFile equal("groups_equal_variance.csv");
  const GroupComparison a = compare_groups(equal.numbers_where("value", "condition", "baseline"),
                                           equal.numbers_where("value", "condition", "coupled"));
  EXPECT_TRUE(a.equal_variances);
  EXPECT_EQ(a.t.kind, TTestKind::student);
  EXPECT_MATCHES_R(a.t.p_value, "groups_equal_variance.student.p");

  const DataFile unequal("groups_unequal_variance.csv");
  const auto x = unequal.numbers_where("value", "condition", "baseline");
  const auto y = unequal.numbers_where("value", "condition", "coupled");
  const GroupComparison b = compare_groups(x, y);
  EXPECT_FALSE(b.equal_variances);
  EXPECT_EQ(b.t.kind, TTestKind::welch);
  EXPECT_MATCHES_R(b.t.p_value, "groups_unequal_variance.welch.p");

  // The F-test's p here is about 4e-5: a threshold below it keeps Student's test.
  ComparisonOptions strict;
  strict.variance_alpha = 1e-6;
  EXPECT_EQ(compare_groups(x, y, strict).t.kind, TTestKind::student);
  strict.variance_alpha = 0.0;
  EXPECT_THROW((void)compare_groups(x, y, strict), std::invalid_argument);
}

TEST(PairedTTest, MatchesRAndCohensDz) {
  const DataFile data("paired_times.csv");
  const PairedComparison c = compare_paired(data.numbers("baseline"), data.numbers("coupled"));
  EXPECT_EQ(c.t.kind, TTestKind::paired);
  expect_t_matches(c.t, "paired_times");
  EXPECT_MATCHES_R(c.cohen_dz, "paired_times.dz");
}

// Published example: Student (1908), the sleep data; the paper reports t = 4.06 on 9 df.
TEST(PairedTTest, Student1908SleepData) {
  const DataFile data("sleep_student1908.csv");
  const TTest t = paired_t_test(data.numbers("drug2"), data.numbers("drug1"));
  expect_t_matches(t, "sleep_student1908");
  EXPECT_NEAR(t.t, 4.06, 0.005);
  EXPECT_EQ(t.df, 9.0);
}

TEST(TTests, RejectBadInput) {
  const std::vector<double> a{1.0, 2.0, 3.0};
  const std::vector<double> b{1.0, 2.0};
  const std::vector<double> one{1.0};
  const std::vector<double> flat{2.0, 2.0, 2.0};
  EXPECT_THROW((void)paired_t_test(a, b), std::invalid_argument);
  EXPECT_THROW((void)welch_t_test(a, one), std::invalid_argument);
  EXPECT_THROW((void)f_test(a, flat), std::invalid_argument);
  EXPECT_THROW((void)student_t_test(a, b, 1.0), std::invalid_argument);
  EXPECT_THROW((void)paired_t_test(flat, flat), std::invalid_argument);
}

TEST(EffectSizes, HedgesCorrectionApproachesOneAndMatchesItsApproximation) {
  // J(df) ~ 1 - 3 / (4 df - 1) to O(df^-2).
  for (double df : {10.0, 30.0, 100.0})
    EXPECT_NEAR(hedges_correction(df), 1.0 - 3.0 / (4.0 * df - 1.0), 0.5 / (df * df));
  EXPECT_NEAR(hedges_correction(1e6), 1.0, 1e-6);
  EXPECT_THROW((void)hedges_correction(1.0), std::invalid_argument);
}

}  // namespace
}  // namespace bodyfollow::stats
