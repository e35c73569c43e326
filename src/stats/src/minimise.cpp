#include "bodyfollow/stats/minimise.hpp"

#include <cmath>
#include <stdexcept>

namespace bodyfollow::stats {

Minimum minimise_brent(const std::function<double(double)>& f, double lo, double hi, double rel_tol,
                       double abs_tol, int max_evaluations) {
  if (!(lo <= hi)) throw std::invalid_argument("minimise_brent: lower bound above upper bound");
  if (!(rel_tol > 0.0) || !(abs_tol > 0.0))
    throw std::invalid_argument("minimise_brent: tolerances must be positive");
  // Fraction of the larger part the golden-section step moves into: (3 - sqrt 5) / 2.
  const double golden = 0.5 * (3.0 - std::sqrt(5.0));

  double a = lo;
  double b = hi;
  // x: best point so far; w: second best; v: the previous w. Parabolas go through all three.
  double x = a + golden * (b - a);
  double w = x;
  double v = x;
  double fx = f(x);
  double fw = fx;
  double fv = fx;
  int evaluations = 1;
  double step = 0.0;       // the step taken last
  double step_prev = 0.0;  // the step before, to judge whether parabolas are converging

  while (evaluations < max_evaluations) {
    const double mid = 0.5 * (a + b);
    const double tol = rel_tol * std::fabs(x) + abs_tol;
    const double tol2 = 2.0 * tol;
    if (std::fabs(x - mid) <= tol2 - 0.5 * (b - a)) break;

    bool parabolic = false;
    if (std::fabs(step_prev) > tol) {
      // Vertex of the parabola through (v, fv), (w, fw), (x, fx), as an offset p / q from x.
      const double r = (x - w) * (fx - fv);
      double q = (x - v) * (fx - fw);
      double p = (x - v) * q - (x - w) * r;
      q = 2.0 * (q - r);
      if (q > 0.0) p = -p;
      q = std::fabs(q);
      // Accept only a step inside (a, b) and shorter than half the step before last, so the
      // interval keeps shrinking at least as fast as golden section on average.
      if (std::fabs(p) < std::fabs(0.5 * q * step_prev) && p > q * (a - x) && p < q * (b - x)) {
        step_prev = step;
        step = p / q;
        const double u = x + step;
        if (u - a < tol2 || b - u < tol2) step = (x < mid) ? tol : -tol;
        parabolic = true;
      }
    }
    if (!parabolic) {
      step_prev = (x < mid) ? b - x : a - x;
      step = golden * step_prev;
    }
    // Never evaluate closer than tol to x: the difference would be rounding noise.
    const double u = std::fabs(step) >= tol ? x + step : x + (step > 0.0 ? tol : -tol);
    const double fu = f(u);
    ++evaluations;

    if (fu <= fx) {
      (u < x ? b : a) = x;
      v = w;
      fv = fw;
      w = x;
      fw = fx;
      x = u;
      fx = fu;
    } else {
      (u < x ? a : b) = u;
      if (fu <= fw || w == x) {
        v = w;
        fv = fw;
        w = u;
        fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u;
        fv = fu;
      }
    }
  }
  return Minimum{x, fx, evaluations};
}

}  // namespace bodyfollow::stats
