#pragma once
// Student's, Welch's and the paired t-test, two-sided, as R's t.test(); the confidence
// interval is that of the mean difference, mean(x) - mean(y), from the same t distribution.
#include <span>
#include <string_view>

namespace bodyfollow::stats {

enum class TTestKind { student, welch, paired };

[[nodiscard]] std::string_view to_string(TTestKind kind);

struct TTest {
  TTestKind kind = TTestKind::student;
  double mean_difference = 0.0;  // mean(x) - mean(y); for paired, mean(x - y)
  double std_error = 0.0;        // of mean_difference
  double t = 0.0;                // mean_difference / std_error
  double df = 0.0;               // Welch: Welch-Satterthwaite, non-integer
  double p_value = 0.0;          // two-sided
  double confidence = 0.95;
  double ci_low = 0.0;  // mean_difference -/+ t_{1-(1-confidence)/2, df} std_error
  double ci_high = 0.0;
};

// Equal variances: pooled variance ((n_x-1)s_x^2 + (n_y-1)s_y^2) / (n_x+n_y-2), df n_x+n_y-2.
[[nodiscard]] TTest student_t_test(std::span<const double> x, std::span<const double> y,
                                   double confidence = 0.95);

// Unequal variances: se^2 = s_x^2/n_x + s_y^2/n_y,
// df = se^4 / ((s_x^2/n_x)^2/(n_x-1) + (s_y^2/n_y)^2/(n_y-1)).
[[nodiscard]] TTest welch_t_test(std::span<const double> x, std::span<const double> y,
                                 double confidence = 0.95);

// One-sample test of d_i = x_i - y_i; x and y must have the same length (same participants,
// same order).
[[nodiscard]] TTest paired_t_test(std::span<const double> x, std::span<const double> y,
                                  double confidence = 0.95);

// Two-sided p and confidence bounds for a statistic t with df degrees of freedom.
[[nodiscard]] double two_sided_t_p_value(double t, double df);
[[nodiscard]] double t_critical_value(double confidence, double df);

}  // namespace bodyfollow::stats
