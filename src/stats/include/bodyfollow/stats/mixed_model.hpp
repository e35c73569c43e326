#pragma once
// Linear mixed model with one random intercept per participant,
//   y = X beta + Z b + e,   b ~ N(0, sigma_b^2 I),   e ~ N(0, sigma^2 I),
// fitted by REML or ML with the likelihood profiled over theta = sigma_b^2 / sigma^2, and
// Satterthwaite degrees of freedom for the fixed effects as lmerTest computes them. The
// derivation is in docs/statistics.md. Example: task_time ~ coupled_share + (1 | participant).
#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace bodyfollow::stats {

enum class FitMethod { reml, ml };

[[nodiscard]] std::string_view to_string(FitMethod method);

struct MixedModelData {
  Eigen::VectorXd response;                    // n
  Eigen::MatrixXd design;                      // n x p, full column rank, p < n
  std::vector<std::string> coefficient_names;  // p
  std::vector<std::string> groups;             // n, the participant of each row
};

struct Predictor {
  std::string name;
  std::vector<double> values;
};

// Design with an "(Intercept)" column of ones followed by the predictors, in order.
[[nodiscard]] MixedModelData random_intercept_data(const std::vector<double>& response,
                                                   const std::vector<Predictor>& predictors,
                                                   const std::vector<std::string>& groups);

struct FixedEffect {
  std::string name;
  double estimate = 0.0;
  double std_error = 0.0;
  double df = 0.0;  // Satterthwaite
  double t = 0.0;
  double p_value = 0.0;  // two-sided, t distribution with df
};

struct MixedModelFit {
  FitMethod method = FitMethod::reml;
  std::vector<FixedEffect> fixed;
  Eigen::MatrixXd covariance;      // of the fixed-effect estimates, sigma^2 (X' H^-1 X)^-1
  double variance_group = 0.0;     // sigma_b^2 (random intercept)
  double variance_residual = 0.0;  // sigma^2
  double log_likelihood = 0.0;     // restricted (REML) or full (ML), as R's logLik()
  double criterion = 0.0;          // -2 log_likelihood: lme4's REMLcrit() or deviance()
  std::size_t observations = 0;
  std::size_t group_count = 0;
  bool singular = false;  // sigma_b^2 = 0, the boundary; Satterthwaite df are then unreliable
  int evaluations = 0;    // of the profiled criterion
};

// Throws std::invalid_argument naming the problem: mismatched sizes, non-finite values,
// fewer than two groups, p >= n, or a rank-deficient design.
[[nodiscard]] MixedModelFit fit_random_intercept(const MixedModelData& data,
                                                 FitMethod method = FitMethod::reml);

}  // namespace bodyfollow::stats
