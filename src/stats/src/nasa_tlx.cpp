#include "bodyfollow/stats/nasa_tlx.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace bodyfollow::stats {

std::string_view to_string(TlxSubscale s) {
  switch (s) {
    case TlxSubscale::mental:
      return "mental";
    case TlxSubscale::physical:
      return "physical";
    case TlxSubscale::temporal:
      return "temporal";
    case TlxSubscale::performance:
      return "performance";
    case TlxSubscale::effort:
      return "effort";
    case TlxSubscale::frustration:
      return "frustration";
  }
  return "unknown";
}

TlxWeights paper_tlx_weights() {
  return TlxWeights{{5, 1, 0, 3, 4, 2}};
}

void validate(const TlxWeights& weights) {
  int total = 0;
  for (std::size_t i = 0; i < kTlxSubscales; ++i) {
    const int w = weights.tallies[i];
    if (w < 0 || w > 5)
      throw std::invalid_argument("NASA-TLX weight of " +
                                  std::string(to_string(all_tlx_subscales()[i])) + " is " +
                                  std::to_string(w) + ", outside 0..5");
    total += w;
  }
  if (total != 15)
    throw std::invalid_argument("NASA-TLX weights sum to " + std::to_string(total) +
                                ", must be 15 (one tally per pairwise comparison)");
}

void validate(const TlxRatings& ratings) {
  for (std::size_t i = 0; i < kTlxSubscales; ++i) {
    const double r = ratings.values[i];
    if (!(std::isfinite(r) && r >= 0.0 && r <= 100.0))
      throw std::invalid_argument("NASA-TLX rating of " +
                                  std::string(to_string(all_tlx_subscales()[i])) + " is " +
                                  std::to_string(r) + ", outside 0..100");
  }
}

double raw_tlx(const TlxRatings& ratings) {
  validate(ratings);
  double sum = 0.0;
  for (double r : ratings.values) sum += r;
  return sum / static_cast<double>(kTlxSubscales);
}

double weighted_tlx(const TlxRatings& ratings, const TlxWeights& weights) {
  validate(ratings);
  validate(weights);
  double sum = 0.0;
  for (std::size_t i = 0; i < kTlxSubscales; ++i)
    sum += static_cast<double>(weights.tallies[i]) * ratings.values[i];
  return sum / 15.0;
}

}  // namespace bodyfollow::stats
