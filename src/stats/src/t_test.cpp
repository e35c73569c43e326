#include "bodyfollow/stats/t_test.hpp"

#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "bodyfollow/stats/descriptive.hpp"
#include "check_confidence.hpp"

namespace bodyfollow::stats {

namespace {

TTest finish(TTestKind kind, double difference, double se, double df, double confidence) {
  if (!(se > 0.0))
    throw std::invalid_argument(std::string(to_string(kind)) +
                                " t-test: the data are constant, the standard error is zero");
  TTest r;
  r.kind = kind;
  r.mean_difference = difference;
  r.std_error = se;
  r.t = difference / se;
  r.df = df;
  r.p_value = two_sided_t_p_value(r.t, df);
  r.confidence = confidence;
  const double half_width = t_critical_value(confidence, df) * se;
  r.ci_low = difference - half_width;
  r.ci_high = difference + half_width;
  return r;
}

}  // namespace

std::string_view to_string(TTestKind kind) {
  switch (kind) {
    case TTestKind::student:
      return "student";
    case TTestKind::welch:
      return "welch";
    case TTestKind::paired:
      return "paired";
  }
  return "unknown";
}

double two_sided_t_p_value(double t, double df) {
  const boost::math::students_t_distribution<double> dist(df);
  return 2.0 * boost::math::cdf(boost::math::complement(dist, std::fabs(t)));
}

double t_critical_value(double confidence, double df) {
  const boost::math::students_t_distribution<double> dist(df);
  return boost::math::quantile(boost::math::complement(dist, 0.5 * (1.0 - confidence)));
}

TTest student_t_test(std::span<const double> x, std::span<const double> y, double confidence) {
  detail::check_confidence(confidence, "student_t_test");
  const auto nx = static_cast<double>(x.size());
  const auto ny = static_cast<double>(y.size());
  const double df = nx + ny - 2.0;
  const double pooled = ((nx - 1.0) * variance(x) + (ny - 1.0) * variance(y)) / df;
  const double se = std::sqrt(pooled * (1.0 / nx + 1.0 / ny));
  return finish(TTestKind::student, mean(x) - mean(y), se, df, confidence);
}

TTest welch_t_test(std::span<const double> x, std::span<const double> y, double confidence) {
  detail::check_confidence(confidence, "welch_t_test");
  const auto nx = static_cast<double>(x.size());
  const auto ny = static_cast<double>(y.size());
  const double ax = variance(x) / nx;
  const double ay = variance(y) / ny;
  const double se2 = ax + ay;
  const double df = se2 * se2 / (ax * ax / (nx - 1.0) + ay * ay / (ny - 1.0));
  return finish(TTestKind::welch, mean(x) - mean(y), std::sqrt(se2), df, confidence);
}

TTest paired_t_test(std::span<const double> x, std::span<const double> y, double confidence) {
  detail::check_confidence(confidence, "paired_t_test");
  if (x.size() != y.size())
    throw std::invalid_argument("paired_t_test: " + std::to_string(x.size()) + " values in x but " +
                                std::to_string(y.size()) + " in y; pairs need equal lengths");
  std::vector<double> d(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) d[i] = x[i] - y[i];
  const auto n = static_cast<double>(d.size());
  const double se = standard_deviation(d) / std::sqrt(n);
  return finish(TTestKind::paired, mean(d), se, n - 1.0, confidence);
}

}  // namespace bodyfollow::stats
