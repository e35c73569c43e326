#pragma once
// The paper's between-condition comparison: an F-test for equal variances decides between
// Student's and Welch's t-test; effect sizes go with it. And the within-subject counterpart.
#include <span>

#include "bodyfollow/stats/descriptive.hpp"
#include "bodyfollow/stats/t_test.hpp"
#include "bodyfollow/stats/variance_test.hpp"

namespace bodyfollow::stats {

struct ComparisonOptions {
  // Variances count as unequal (Welch) when the F-test's p is below this, else Student.
  double variance_alpha = 0.05;
  // Level of the mean-difference and variance-ratio confidence intervals.
  double confidence = 0.95;
};

struct GroupComparison {
  Descriptives x;
  Descriptives y;
  VarianceTest variance;
  bool equal_variances = true;  // variance.p_value >= options.variance_alpha
  TTest t;                      // kind says which test was used
  // Standardised mean difference (mean_x - mean_y) / s_pooled, with the pooled SD of
  // Student's test whichever test was chosen, so d stays comparable across comparisons.
  double cohen_d = 0.0;
  // Small-sample corrected d: g = J(df) d, J(df) = Gamma(df/2) / (sqrt(df/2) Gamma((df-1)/2)),
  // df = n_x + n_y - 2 (the exact factor, not the 1 - 3/(4 df - 1) approximation).
  double hedges_g = 0.0;
};

[[nodiscard]] GroupComparison compare_groups(std::span<const double> x, std::span<const double> y,
                                             const ComparisonOptions& options = {});

struct PairedComparison {
  Descriptives x;
  Descriptives y;
  Descriptives difference;  // of x_i - y_i
  TTest t;
  double cohen_dz = 0.0;  // mean(d) / sd(d)
};

[[nodiscard]] PairedComparison compare_paired(std::span<const double> x, std::span<const double> y,
                                              double confidence = 0.95);

// Hedges' correction factor J(df) above; df > 1.
[[nodiscard]] double hedges_correction(double df);

}  // namespace bodyfollow::stats
