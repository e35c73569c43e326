#pragma once
// Summaries of Likert items (ease of use, ease of learning, confidence, preference): ordinal
// answers, so median and IQR first; mean and SD too, as studies commonly report them.
#include <cstddef>
#include <span>
#include <vector>

namespace bodyfollow::stats {

struct LikertScale {
  int lowest = 1;
  int highest = 5;  // the paper's questionnaires use five-point scales
};

struct LikertSummary {
  LikertScale scale;
  std::size_t n = 0;
  double median = 0.0;
  double q1 = 0.0;  // quantiles as R's quantile(type = 7)
  double q3 = 0.0;
  double iqr = 0.0;  // q3 - q1
  double mean = 0.0;
  double sd = 0.0;  // NaN for one answer
  // counts[k]: answers equal to scale.lowest + k.
  std::vector<std::size_t> counts;
};

// Throws std::invalid_argument on an empty sample, an invalid scale, or an answer outside
// the scale (naming its index and value).
[[nodiscard]] LikertSummary summarise_likert(std::span<const int> answers,
                                             const LikertScale& scale = {});

}  // namespace bodyfollow::stats
