// Brent's minimiser: finds interior and boundary minima to its tolerance, in few evaluations.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "bodyfollow/stats/minimise.hpp"

namespace bodyfollow::stats {
namespace {

TEST(MinimiseBrent, FindsInteriorMinimumOfSmoothFunctions) {
  const Minimum q = minimise_brent([](double x) { return (x - 1.234567) * (x - 1.234567); }, -5, 5);
  EXPECT_NEAR(q.x, 1.234567, 1e-8);
  // cos has its minimum at pi on [2, 4]; Brent should need far fewer than golden section's
  // ~50 evaluations. A minimum's location is known only to about sqrt(machine epsilon)
  // relative (the function is flat to rounding there), hence 5e-8 here.
  const Minimum c = minimise_brent([](double x) { return std::cos(x); }, 2.0, 4.0);
  EXPECT_NEAR(c.x, std::acos(-1.0), 5e-8);
  EXPECT_LT(c.evaluations, 30);
  // A non-quadratic shape: x^4 - 3x, minimum at (3/4)^(1/3).
  const Minimum f = minimise_brent([](double x) { return x * x * x * x - 3.0 * x; }, 0.0, 3.0);
  EXPECT_NEAR(f.x, std::cbrt(0.75), 1e-7);
}

TEST(MinimiseBrent, ConvergesToTheBoundForMonotoneFunctions) {
  const Minimum m = minimise_brent([](double x) { return x; }, 0.0, 1.0);
  EXPECT_NEAR(m.x, 0.0, 1e-9);
  const Minimum n = minimise_brent([](double x) { return -x; }, 0.0, 1.0);
  EXPECT_NEAR(n.x, 1.0, 1e-9);
}

TEST(MinimiseBrent, RejectsBadArguments) {
  auto f = [](double x) { return x * x; };
  EXPECT_THROW((void)minimise_brent(f, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW((void)minimise_brent(f, 0.0, 1.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace bodyfollow::stats
