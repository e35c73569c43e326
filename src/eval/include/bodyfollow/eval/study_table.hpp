#pragma once
// The study's results tables as CSV text (layout: docs/study.md, "The study folder"): trials.csv, a
// row per trial in protocol order, and subtasks.csv, a row per object handled. Every number
// is printed with %.6g so a table depends only on the trials' results, never on when or
// where they ran (a resumed study's tables equal an uninterrupted run's byte for byte).
#include <string>
#include <vector>

#include "bodyfollow/eval/study_protocol.hpp"
#include "bodyfollow/eval/trial_runner.hpp"

namespace bodyfollow::eval {

[[nodiscard]] std::string trials_csv_header();
// `log` is the session log's path relative to the study folder.
[[nodiscard]] std::string trials_csv_row(const PlannedTrial& trial, const TrialResult& result,
                                         const std::string& log);

[[nodiscard]] std::string subtasks_csv_header();
[[nodiscard]] std::vector<std::string> subtasks_csv_rows(const PlannedTrial& trial,
                                                         const TrialResult& result);

// A failure reason as one CSV field: commas, quotes and line breaks become spaces.
[[nodiscard]] std::string csv_safe(std::string text);

}  // namespace bodyfollow::eval
