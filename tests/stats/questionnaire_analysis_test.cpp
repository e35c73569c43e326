// The questionnaire analysis on the committed example matches R's per-condition summaries and
// paired t-test, and handles participants who answered only one condition.
#include <gtest/gtest.h>

#include <sstream>

#include "bodyfollow/stats/questionnaire_analysis.hpp"
#include "reference_values.hpp"

namespace bodyfollow::stats {
namespace {

TEST(QuestionnaireAnalysis, ExampleMatchesR) {
  const auto rows = read_questionnaire(std::string(BODYFOLLOW_SOURCE_DIR) +
                                       "/tests/stats/data/questionnaire_example.csv");
  const QuestionnaireAnalysis a = analyse_questionnaire(rows);
  ASSERT_EQ(a.conditions.size(), 2u);
  EXPECT_EQ(a.conditions[0].condition, "baseline");
  for (const ConditionSummary& c : a.conditions) {
    const std::string p = "questionnaire." + c.condition;
    EXPECT_EQ(c.participants, 12u);
    EXPECT_MATCHES_R(c.weighted_tlx.mean, p + ".weighted_tlx_mean");
    EXPECT_MATCHES_R(c.raw_tlx.mean, p + ".raw_tlx_mean");
    EXPECT_MATCHES_R(c.ease_of_use.median, p + ".ease_of_use.median");
    EXPECT_MATCHES_R(c.preference.q3, p + ".preference.q3");
  }
  ASSERT_TRUE(a.comparison.has_value());
  EXPECT_EQ(a.comparison->participants.size(), 12u);
  EXPECT_TRUE(a.comparison->unmatched.empty());
  const TTest& t = a.comparison->weighted_tlx.t;
  EXPECT_MATCHES_R(t.t, "questionnaire.weighted_tlx_paired.statistic");
  EXPECT_MATCHES_R(t.df, "questionnaire.weighted_tlx_paired.df");
  EXPECT_MATCHES_R(t.p_value, "questionnaire.weighted_tlx_paired.p");
  EXPECT_MATCHES_R(t.ci_low, "questionnaire.weighted_tlx_paired.ci_low");
  EXPECT_MATCHES_R(t.ci_high, "questionnaire.weighted_tlx_paired.ci_high");
}

TEST(QuestionnaireAnalysis, UnmatchedParticipantsAreLeftOutAndListed) {
  std::istringstream in(
      "participant,condition,mental,physical,temporal,performance,effort,frustration,"
      "ease_of_use,ease_of_learning,confidence,preference\n"
      "P01,baseline,70,20,55,40,65,30,3,4,3,2\n"
      "P01,coupled,50,20,55,30,45,20,4,4,4,4\n"
      "P02,baseline,60,30,50,45,60,35,2,3,3,2\n"
      "P02,coupled,45,25,50,30,50,30,4,5,4,5\n"
      "P03,baseline,80,40,60,50,70,40,2,3,2,1\n"
      "P04,coupled,40,20,40,20,40,20,5,5,5,5\n"
      "P05,phase2,40,20,40,20,40,20,5,5,5,5\n");
  const QuestionnaireAnalysis a = analyse_questionnaire(parse_questionnaire(in, "q.csv"));
  ASSERT_EQ(a.conditions.size(), 3u);
  EXPECT_EQ(a.conditions[2].condition, "phase2");
  ASSERT_TRUE(a.comparison.has_value());
  EXPECT_EQ(a.comparison->participants, (std::vector<std::string>{"P01", "P02"}));
  EXPECT_EQ(a.comparison->unmatched, (std::vector<std::string>{"P03", "P04"}));
  // Paired weighted-TLX differences from the paper's weights, computed by hand:
  // P01: (5*70+20+3*40+4*65+2*30)/15 - (5*50+20+3*30+4*45+2*20)/15 = 54 - 38.666.. = 15.333..
  // P02: (300+30+135+240+70)/15 - (225+25+90+200+60)/15 = 51.666.. - 40 = 11.666..
  EXPECT_NEAR(a.comparison->weighted_tlx.t.mean_difference, (15.0 + 1.0 / 3 + 11.0 + 2.0 / 3) / 2,
              1e-12);
}

}  // namespace
}  // namespace bodyfollow::stats
