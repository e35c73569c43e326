#pragma once
// Sample summaries used by every test: mean, unbiased variance, quantiles as R computes them.
#include <span>

namespace bodyfollow::stats {

// Arithmetic mean; throws std::invalid_argument on an empty sample or a non-finite value.
[[nodiscard]] double mean(std::span<const double> x);

// Unbiased sample variance (divisor n - 1), as R's var(); needs at least two values.
[[nodiscard]] double variance(std::span<const double> x);

[[nodiscard]] double standard_deviation(std::span<const double> x);

// Quantile p in [0, 1] by linear interpolation between order statistics, R's default
// quantile(type = 7): h = (n - 1) p, x[floor h] + (h - floor h) (x[floor h + 1] - x[floor h]).
[[nodiscard]] double quantile(std::span<const double> x, double p);

[[nodiscard]] double median(std::span<const double> x);

// n, mean, standard deviation of one sample (sd is NaN for n = 1).
struct Descriptives {
  std::size_t n = 0;
  double mean = 0.0;
  double sd = 0.0;
};
[[nodiscard]] Descriptives describe_sample(std::span<const double> x);

}  // namespace bodyfollow::stats
