#pragma once
// The questionnaire part of the study analysis: per condition, the raw and weighted NASA-TLX
// and the four Likert items; between two conditions, the paired comparison of the TLX over
// the participants who answered both (the paper's within-subject design).
#include <optional>
#include <string>
#include <vector>

#include "bodyfollow/stats/descriptive.hpp"
#include "bodyfollow/stats/group_comparison.hpp"
#include "bodyfollow/stats/likert.hpp"
#include "bodyfollow/stats/questionnaire_csv.hpp"

namespace bodyfollow::stats {

struct ConditionSummary {
  std::string condition;
  std::size_t participants = 0;
  Descriptives raw_tlx;
  Descriptives weighted_tlx;
  LikertSummary ease_of_use;
  LikertSummary ease_of_learning;
  LikertSummary confidence;
  LikertSummary preference;
};

struct PairedTlxComparison {
  std::string first;  // condition names: differences are first - second
  std::string second;
  std::vector<std::string> participants;  // in both conditions, sorted
  std::vector<std::string> unmatched;     // in only one of them (left out)
  PairedComparison weighted_tlx;
  PairedComparison raw_tlx;
};

struct QuestionnaireAnalysis {
  std::vector<ConditionSummary> conditions;  // in order of first appearance in the file
  // Present when both named conditions occur and at least two participants answered both.
  std::optional<PairedTlxComparison> comparison;
};

// first / second: the conditions to compare (the paper: "baseline" vs "coupled").
[[nodiscard]] QuestionnaireAnalysis analyse_questionnaire(
    const std::vector<QuestionnaireResponse>& responses, const LikertScale& scale = {},
    const std::string& first = "baseline", const std::string& second = "coupled");

}  // namespace bodyfollow::stats
