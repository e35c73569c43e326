#pragma once
// F-test for equality of two variances, two-sided, as R's var.test(x, y).
#include <span>

namespace bodyfollow::stats {

struct VarianceTest {
  double variance_x = 0.0;
  double variance_y = 0.0;
  double f = 0.0;               // variance_x / variance_y
  double df_numerator = 0.0;    // n_x - 1
  double df_denominator = 0.0;  // n_y - 1
  double p_value = 0.0;         // two-sided: 2 min(P(F <= f), P(F >= f))
  double confidence = 0.95;
  double ratio_ci_low = 0.0;  // confidence interval of sigma_x^2 / sigma_y^2
  double ratio_ci_high = 0.0;
};

// Each sample needs at least two finite values and a non-zero variance; throws
// std::invalid_argument otherwise. confidence in (0, 1).
[[nodiscard]] VarianceTest f_test(std::span<const double> x, std::span<const double> y,
                                  double confidence = 0.95);

}  // namespace bodyfollow::stats
