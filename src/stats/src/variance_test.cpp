#include "bodyfollow/stats/variance_test.hpp"

#include <algorithm>
#include <boost/math/distributions/fisher_f.hpp>
#include <stdexcept>

#include "bodyfollow/stats/descriptive.hpp"
#include "check_confidence.hpp"

namespace bodyfollow::stats {

VarianceTest f_test(std::span<const double> x, std::span<const double> y, double confidence) {
  detail::check_confidence(confidence, "f_test");
  VarianceTest r;
  r.variance_x = variance(x);
  r.variance_y = variance(y);
  if (!(r.variance_x > 0.0) || !(r.variance_y > 0.0))
    throw std::invalid_argument("f_test: a sample has zero variance, the ratio is undefined");
  r.f = r.variance_x / r.variance_y;
  r.df_numerator = static_cast<double>(x.size() - 1);
  r.df_denominator = static_cast<double>(y.size() - 1);
  const boost::math::fisher_f_distribution<double> dist(r.df_numerator, r.df_denominator);
  const double lower = boost::math::cdf(dist, r.f);
  const double upper = boost::math::cdf(boost::math::complement(dist, r.f));
  r.p_value = std::min(1.0, 2.0 * std::min(lower, upper));
  r.confidence = confidence;
  const double tail = 0.5 * (1.0 - confidence);
  r.ratio_ci_low = r.f / boost::math::quantile(boost::math::complement(dist, tail));
  r.ratio_ci_high = r.f / boost::math::quantile(dist, tail);
  return r;
}

}  // namespace bodyfollow::stats
