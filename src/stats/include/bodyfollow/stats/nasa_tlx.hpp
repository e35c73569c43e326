#pragma once
// NASA Task Load Index: six subscale ratings on 0..100, raw (unweighted mean) and weighted
// by the 15 pairwise comparisons (each subscale's tally, 0..5, summing to 15).
#include <array>
#include <string_view>

namespace bodyfollow::stats {

enum class TlxSubscale { mental, physical, temporal, performance, effort, frustration };

inline constexpr std::size_t kTlxSubscales = 6;

// "mental", "physical", ... : the CSV column names as well (docs/statistics.md).
[[nodiscard]] std::string_view to_string(TlxSubscale s);
[[nodiscard]] constexpr std::array<TlxSubscale, kTlxSubscales> all_tlx_subscales() {
  return {TlxSubscale::mental,      TlxSubscale::physical, TlxSubscale::temporal,
          TlxSubscale::performance, TlxSubscale::effort,   TlxSubscale::frustration};
}

// Ratings in subscale order; each in [0, 100] (performance: 0 = perfect, 100 = failure).
struct TlxRatings {
  std::array<double, kTlxSubscales> values{};
};

// Pairwise-comparison tallies in subscale order.
struct TlxWeights {
  std::array<int, kTlxSubscales> tallies{};
};

// The paper's weights (Sec. IV): mental 5, physical 1, temporal 0, performance 3, effort 4,
// frustration 2.
[[nodiscard]] TlxWeights paper_tlx_weights();

// Throws std::invalid_argument naming the subscale when a tally is outside 0..5, or the
// total when the tallies do not sum to 15.
void validate(const TlxWeights& weights);
// Throws std::invalid_argument naming the subscale when a rating is outside [0, 100] or
// not finite.
void validate(const TlxRatings& ratings);

// Mean of the six ratings.
[[nodiscard]] double raw_tlx(const TlxRatings& ratings);
// sum_i w_i r_i / 15; validates both arguments.
[[nodiscard]] double weighted_tlx(const TlxRatings& ratings, const TlxWeights& weights);

}  // namespace bodyfollow::stats
