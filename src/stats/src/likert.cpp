#include "bodyfollow/stats/likert.hpp"

#include <limits>
#include <stdexcept>
#include <string>

#include "bodyfollow/stats/descriptive.hpp"

namespace bodyfollow::stats {

LikertSummary summarise_likert(std::span<const int> answers, const LikertScale& scale) {
  if (scale.highest <= scale.lowest)
    throw std::invalid_argument("summarise_likert: scale " + std::to_string(scale.lowest) + ".." +
                                std::to_string(scale.highest) + " is empty");
  if (answers.empty()) throw std::invalid_argument("summarise_likert: no answers");
  LikertSummary s;
  s.scale = scale;
  s.n = answers.size();
  s.counts.assign(static_cast<std::size_t>(scale.highest - scale.lowest + 1), 0);
  std::vector<double> values;
  values.reserve(answers.size());
  for (std::size_t i = 0; i < answers.size(); ++i) {
    const int a = answers[i];
    if (a < scale.lowest || a > scale.highest)
      throw std::invalid_argument("summarise_likert: answer " + std::to_string(i) + " is " +
                                  std::to_string(a) + ", outside " + std::to_string(scale.lowest) +
                                  ".." + std::to_string(scale.highest));
    ++s.counts[static_cast<std::size_t>(a - scale.lowest)];
    values.push_back(static_cast<double>(a));
  }
  s.median = median(values);
  s.q1 = quantile(values, 0.25);
  s.q3 = quantile(values, 0.75);
  s.iqr = s.q3 - s.q1;
  s.mean = mean(values);
  s.sd = values.size() > 1 ? standard_deviation(values) : std::numeric_limits<double>::quiet_NaN();
  return s;
}

}  // namespace bodyfollow::stats
