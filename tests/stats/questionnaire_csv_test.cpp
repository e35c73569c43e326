// The questionnaire CSV reader: the committed example reads back with the R-computed scores;
// a missing column, an out-of-range score and a duplicated participant each fail naming the
// row and the column.
#include <gtest/gtest.h>

#include <sstream>

#include "bodyfollow/stats/group_comparison.hpp"
#include "bodyfollow/stats/questionnaire_csv.hpp"
#include "reference_values.hpp"

namespace bodyfollow::stats {
namespace {

const std::string kHeader =
    "participant,condition,mental,physical,temporal,performance,effort,frustration,"
    "ease_of_use,ease_of_learning,confidence,preference";

std::vector<QuestionnaireResponse> parse(const std::string& text) {
  std::istringstream in(text);
  return parse_questionnaire(in, "q.csv");
}

// Runs parse and returns the error it must throw.
QuestionnaireError error_of(const std::string& text) {
  try {
    (void)parse(text);
  } catch (const QuestionnaireError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return QuestionnaireError("", 0, "", "");
}

TEST(QuestionnaireCsv, ExampleFileMatchesR) {
  const auto rows = read_questionnaire(std::string(BODYFOLLOW_SOURCE_DIR) +
                                       "/tests/stats/data/questionnaire_example.csv");
  ASSERT_EQ(rows.size(), 24u);
  EXPECT_EQ(rows[0].participant, "P01");
  EXPECT_EQ(rows[0].row, 2u);
  EXPECT_FALSE(rows[0].own_weights);
  for (const char* cond : {"baseline", "coupled"}) {
    std::vector<double> weighted, raw;
    std::vector<int> items[4];
    for (const QuestionnaireResponse& r : rows) {
      if (r.condition != cond) continue;
      weighted.push_back(r.weighted_tlx());
      raw.push_back(r.raw_tlx());
      items[0].push_back(r.ease_of_use);
      items[1].push_back(r.ease_of_learning);
      items[2].push_back(r.confidence);
      items[3].push_back(r.preference);
    }
    const std::string p = std::string("questionnaire.") + cond;
    EXPECT_MATCHES_R(mean(weighted), p + ".weighted_tlx_mean");
    EXPECT_MATCHES_R(mean(raw), p + ".raw_tlx_mean");
    const char* names[4] = {"ease_of_use", "ease_of_learning", "confidence", "preference"};
    for (int i = 0; i < 4; ++i) {
      const LikertSummary s = summarise_likert(items[i]);
      const std::string k = p + "." + names[i];
      EXPECT_MATCHES_R(s.median, k + ".median");
      EXPECT_MATCHES_R(s.q1, k + ".q1");
      EXPECT_MATCHES_R(s.q3, k + ".q3");
      EXPECT_MATCHES_R(s.mean, k + ".mean");
      EXPECT_MATCHES_R(s.sd, k + ".sd");
    }
  }
  // The within-subject comparison of the weighted TLX (rows alternate baseline, coupled).
  std::vector<double> b, c;
  for (const QuestionnaireResponse& r : rows)
    (r.condition == "baseline" ? b : c).push_back(r.weighted_tlx());
  const TTest t = paired_t_test(b, c);
  EXPECT_MATCHES_R(t.t, "questionnaire.weighted_tlx_paired.statistic");
  EXPECT_MATCHES_R(t.p_value, "questionnaire.weighted_tlx_paired.p");
}

TEST(QuestionnaireCsv, OwnWeightsColumnsAreUsed) {
  const auto rows = parse(kHeader +
                          ",w_mental,w_physical,w_temporal,w_performance,w_effort,w_frustration\n"
                          "P01,coupled,70,20,55,40,65,30,4,4,5,5,0,0,0,5,5,5\n");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_TRUE(rows[0].own_weights);
  EXPECT_DOUBLE_EQ(rows[0].weighted_tlx(), (40 + 65 + 30) / 3.0);
}

TEST(QuestionnaireCsv, ColumnOrderIsFreeAndCommentsAndCrLfAreAccepted) {
  const auto rows = parse(
      "# exported 2026-12-14\r\n"
      "condition,participant,mental,physical,temporal,performance,effort,frustration,"
      "preference,confidence,ease_of_learning,ease_of_use\r\n"
      "coupled, P07 ,70,20,55,40,65,30,5,4,3,2\r\n");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].participant, "P07");
  EXPECT_EQ(rows[0].row, 3u);
  EXPECT_EQ(rows[0].ease_of_use, 2);
  EXPECT_EQ(rows[0].preference, 5);
  EXPECT_DOUBLE_EQ(rows[0].weighted_tlx(), 54.0);
}

TEST(QuestionnaireCsv, MissingColumnNamesHeaderRowAndColumn) {
  std::string header = kHeader;
  header.erase(header.find(",effort"), 7);
  const QuestionnaireError e = error_of(header + "\nP01,coupled,70,20,55,40,30,4,4,5,5\n");
  EXPECT_EQ(e.row(), 1u);
  EXPECT_EQ(e.column(), "effort");
  EXPECT_NE(std::string(e.what()).find("q.csv:1: column 'effort': missing column"),
            std::string::npos)
      << e.what();
  // Only some of the weight columns.
  const QuestionnaireError w = error_of(kHeader + ",w_mental\nP01,coupled,1,1,1,1,1,1,1,1,1,1,5\n");
  EXPECT_EQ(w.column(), "w_physical");
}

TEST(QuestionnaireCsv, OutOfRangeScoresNameRowAndColumn) {
  const QuestionnaireError tlx = error_of(kHeader +
                                          "\nP01,baseline,70,20,55,40,65,30,4,4,5,5"
                                          "\nP02,baseline,70,20,155,40,65,30,4,4,5,5\n");
  EXPECT_EQ(tlx.row(), 3u);
  EXPECT_EQ(tlx.column(), "temporal");
  EXPECT_NE(std::string(tlx.what()).find("q.csv:3: column 'temporal': rating 155 is outside"),
            std::string::npos)
      << tlx.what();
  const QuestionnaireError likert =
      error_of(kHeader + "\nP01,baseline,70,20,55,40,65,30,4,6,5,5\n");
  EXPECT_EQ(likert.row(), 2u);
  EXPECT_EQ(likert.column(), "ease_of_learning");
  EXPECT_NE(std::string(likert.what()).find("score 6 is outside 1..5"), std::string::npos)
      << likert.what();
  const QuestionnaireError weights =
      error_of(kHeader +
               ",w_mental,w_physical,w_temporal,w_performance,w_effort,w_frustration\n"
               "P01,coupled,70,20,55,40,65,30,4,4,5,5,5,1,0,3,4,1\n");
  EXPECT_EQ(weights.row(), 2u);
  EXPECT_NE(std::string(weights.what()).find("weights sum to 14"), std::string::npos)
      << weights.what();
}

TEST(QuestionnaireCsv, DuplicatedParticipantNamesBothRows) {
  const QuestionnaireError e = error_of(kHeader +
                                        "\nP01,baseline,70,20,55,40,65,30,4,4,5,5"
                                        "\nP01,coupled,70,20,55,40,65,30,4,4,5,5"
                                        "\nP01,baseline,60,20,55,40,65,30,4,4,5,5\n");
  EXPECT_EQ(e.row(), 4u);
  EXPECT_EQ(e.column(), "participant");
  EXPECT_NE(std::string(e.what()).find("already given in row 2"), std::string::npos) << e.what();
}

TEST(QuestionnaireCsv, MalformedValuesAndShapes) {
  EXPECT_EQ(error_of(kHeader + "\nP01,baseline,70,20,55,40,65,30,4,4,5\n").row(), 2u);
  EXPECT_EQ(error_of(kHeader + "\nP01,baseline,70,x,55,40,65,30,4,4,5,5\n").column(), "physical");
  EXPECT_EQ(error_of(kHeader + "\nP01,baseline,70,20,55,40,65,30,4.5,4,5,5\n").column(),
            "ease_of_use");
  EXPECT_EQ(error_of(kHeader + "\n,baseline,70,20,55,40,65,30,4,4,5,5\n").column(), "participant");
  EXPECT_EQ(error_of(kHeader + ",age\n").column(), "age");
  EXPECT_EQ(error_of("").row(), 0u);
  EXPECT_THROW((void)read_questionnaire("/nonexistent/q.csv"), QuestionnaireError);
}

}  // namespace
}  // namespace bodyfollow::stats
