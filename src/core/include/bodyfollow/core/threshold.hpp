#pragma once
// The threshold function Gamma of eq. (1), and the forms the controller uses.
#include <cstdint>

namespace bodyfollow::core {

// Eq. (1): Gamma(s; tau, u) = u if s > tau, -u if s < -tau, 0 otherwise.
[[nodiscard]] constexpr double threshold(double s, double tau, double u) {
  if (s > tau) return u;
  if (s < -tau) return -u;
  return 0.0;
}

// Eq. (1) with a threshold per direction: u if s > upper, -u if s < lower, 0 otherwise.
// threshold(s, tau, u) == threshold(s, -tau, tau, u). Eq. 2 needs it: its thresholds are a
// fraction of the tilt range's bound in each direction, and the tilt range is asymmetric.
[[nodiscard]] constexpr double threshold(double s, double lower, double upper, double u) {
  if (s > upper) return u;
  if (s < lower) return -u;
  return 0.0;
}

// Which side a hysteretic threshold fired on last tick: +1 above, -1 below, 0 neither.
struct ThresholdLatch {
  std::int8_t side = 0;
  friend bool operator==(const ThresholdLatch&, const ThresholdLatch&) = default;
};

// Eq. (1) with a hysteresis band >= 0: a side that fired stays on until s is `band` back
// inside its threshold. band = 0 is eq. (1) exactly. Needs band < (upper - lower) / 2 so
// the two sides never overlap (the configuration checks it).
[[nodiscard]] constexpr double hysteretic_threshold(double s, double lower, double upper,
                                                    double band, double u, ThresholdLatch& latch) {
  std::int8_t side = 0;
  if (s > upper || (latch.side > 0 && s > upper - band)) {
    side = 1;
  } else if (s < lower || (latch.side < 0 && s < lower + band)) {
    side = -1;
  }
  latch.side = side;
  return side > 0 ? u : (side < 0 ? -u : 0.0);
}

}  // namespace bodyfollow::core
