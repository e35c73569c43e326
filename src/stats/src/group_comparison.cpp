#include "bodyfollow/stats/group_comparison.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace bodyfollow::stats {

double hedges_correction(double df) {
  if (!(df > 1.0))
    throw std::invalid_argument("hedges_correction: df " + std::to_string(df) + " must exceed 1");
  // Through log-gamma: Gamma(df/2) overflows for df beyond ~340.
  return std::exp(std::lgamma(0.5 * df) - std::lgamma(0.5 * (df - 1.0)) - 0.5 * std::log(0.5 * df));
}

GroupComparison compare_groups(std::span<const double> x, std::span<const double> y,
                               const ComparisonOptions& options) {
  if (!(options.variance_alpha > 0.0 && options.variance_alpha < 1.0))
    throw std::invalid_argument("compare_groups: variance_alpha " +
                                std::to_string(options.variance_alpha) + " is outside (0, 1)");
  GroupComparison r;
  r.x = describe_sample(x);
  r.y = describe_sample(y);
  r.variance = f_test(x, y, options.confidence);
  r.equal_variances = r.variance.p_value >= options.variance_alpha;
  r.t = r.equal_variances ? student_t_test(x, y, options.confidence)
                          : welch_t_test(x, y, options.confidence);
  const auto nx = static_cast<double>(x.size());
  const auto ny = static_cast<double>(y.size());
  const double df = nx + ny - 2.0;
  const double pooled_sd =
      std::sqrt(((nx - 1.0) * r.variance.variance_x + (ny - 1.0) * r.variance.variance_y) / df);
  r.cohen_d = (r.x.mean - r.y.mean) / pooled_sd;
  r.hedges_g = hedges_correction(df) * r.cohen_d;
  return r;
}

PairedComparison compare_paired(std::span<const double> x, std::span<const double> y,
                                double confidence) {
  PairedComparison r;
  r.t = paired_t_test(x, y, confidence);  // checks the lengths first
  r.x = describe_sample(x);
  r.y = describe_sample(y);
  std::vector<double> d(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) d[i] = x[i] - y[i];
  r.difference = describe_sample(d);
  r.cohen_dz = r.difference.mean / r.difference.sd;
  return r;
}

}  // namespace bodyfollow::stats
