#include "bodyfollow/stats/descriptive.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace bodyfollow::stats {

namespace {

void require_finite(std::span<const double> x, std::size_t min_n, const char* what) {
  if (x.size() < min_n)
    throw std::invalid_argument(std::string(what) + ": needs at least " + std::to_string(min_n) +
                                " values, got " + std::to_string(x.size()));
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]))
      throw std::invalid_argument(std::string(what) + ": value " + std::to_string(i) +
                                  " is not finite");
}

}  // namespace

double mean(std::span<const double> x) {
  require_finite(x, 1, "mean");
  double sum = 0.0;
  for (double v : x) sum += v;
  return sum / static_cast<double>(x.size());
}

double variance(std::span<const double> x) {
  require_finite(x, 2, "variance");
  // Two passes: the centred sum of squares keeps precision when the mean is large.
  const double m = mean(x);
  double ss = 0.0;
  for (double v : x) ss += (v - m) * (v - m);
  return ss / static_cast<double>(x.size() - 1);
}

double standard_deviation(std::span<const double> x) {
  return std::sqrt(variance(x));
}

double quantile(std::span<const double> x, double p) {
  require_finite(x, 1, "quantile");
  if (!(p >= 0.0 && p <= 1.0))
    throw std::invalid_argument("quantile: probability " + std::to_string(p) +
                                " is outside [0, 1]");
  std::vector<double> sorted(x.begin(), x.end());
  std::sort(sorted.begin(), sorted.end());
  const double h = static_cast<double>(sorted.size() - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

double median(std::span<const double> x) {
  return quantile(x, 0.5);
}

Descriptives describe_sample(std::span<const double> x) {
  Descriptives d;
  d.n = x.size();
  d.mean = mean(x);
  d.sd = x.size() > 1 ? standard_deviation(x) : std::numeric_limits<double>::quiet_NaN();
  return d;
}

}  // namespace bodyfollow::stats
