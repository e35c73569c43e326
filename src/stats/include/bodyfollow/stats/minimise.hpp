#pragma once
// One-dimensional minimisation on a closed interval (Brent: golden section with parabolic
// steps), used to profile the mixed model's likelihood over its one variance ratio.
#include <functional>

namespace bodyfollow::stats {

struct Minimum {
  double x = 0.0;
  double value = 0.0;
  int evaluations = 0;
};

// Minimises f on [lo, hi] to a location tolerance of rel_tol * |x| + abs_tol. Finds a local
// minimum; callers that cannot rule out several bracket it first (see mixed_model.cpp).
// Throws std::invalid_argument if lo > hi or a tolerance is not positive.
[[nodiscard]] Minimum minimise_brent(const std::function<double(double)>& f, double lo, double hi,
                                     double rel_tol = 1e-10, double abs_tol = 1e-12,
                                     int max_evaluations = 500);

}  // namespace bodyfollow::stats
