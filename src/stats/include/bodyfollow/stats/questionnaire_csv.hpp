#pragma once
// Strict reader of the questionnaire CSV (one row per participant and condition: NASA-TLX
// ratings, optional own TLX weights, and the four Likert items). Layout: docs/statistics.md.
#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

#include "bodyfollow/stats/likert.hpp"
#include "bodyfollow/stats/nasa_tlx.hpp"

namespace bodyfollow::stats {

struct QuestionnaireResponse {
  std::string participant;
  std::string condition;  // e.g. "baseline", "coupled", "phase2"
  TlxRatings tlx;
  TlxWeights weights;        // the participant's own tallies, or the options' default
  bool own_weights = false;  // whether the file gave w_* columns
  int ease_of_use = 0;
  int ease_of_learning = 0;
  int confidence = 0;
  int preference = 0;   // low = prefers the baseline, high = prefers coupled control
  std::size_t row = 0;  // line in the file, header = 1

  [[nodiscard]] double raw_tlx() const;
  [[nodiscard]] double weighted_tlx() const;
};

struct QuestionnaireOptions {
  LikertScale likert;                                // range of the four Likert columns
  TlxWeights default_weights = paper_tlx_weights();  // used when the file has no w_* columns
};

// Every problem is reported by the first one found, naming the file, the row (line number,
// header = 1) and the column.
class QuestionnaireError : public std::runtime_error {
 public:
  QuestionnaireError(std::string source, std::size_t row, std::string column,
                     const std::string& message);
  [[nodiscard]] const std::string& source() const { return source_; }
  [[nodiscard]] std::size_t row() const { return row_; }
  [[nodiscard]] const std::string& column() const { return column_; }

 private:
  std::string source_;
  std::size_t row_;
  std::string column_;
};

// source names the input in errors (a file name). Throws QuestionnaireError.
[[nodiscard]] std::vector<QuestionnaireResponse> parse_questionnaire(
    std::istream& in, const std::string& source, const QuestionnaireOptions& options = {});

[[nodiscard]] std::vector<QuestionnaireResponse> read_questionnaire(
    const std::filesystem::path& file, const QuestionnaireOptions& options = {});

}  // namespace bodyfollow::stats
