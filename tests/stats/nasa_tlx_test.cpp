// NASA-TLX scores: raw mean, weighted by the paper's or a participant's tallies, validated.
#include <gtest/gtest.h>

#include <stdexcept>

#include "bodyfollow/stats/nasa_tlx.hpp"

namespace bodyfollow::stats {
namespace {

TEST(NasaTlx, PaperWeightsAreTheSpecsAndValid) {
  const TlxWeights w = paper_tlx_weights();
  EXPECT_EQ(w.tallies, (std::array<int, 6>{5, 1, 0, 3, 4, 2}));
  EXPECT_NO_THROW(validate(w));
}

TEST(NasaTlx, RawIsTheMeanAndWeightedTheTallyAverage) {
  const TlxRatings r{{70, 20, 55, 40, 65, 30}};
  EXPECT_DOUBLE_EQ(raw_tlx(r), (70 + 20 + 55 + 40 + 65 + 30) / 6.0);
  // 5*70 + 1*20 + 0*55 + 3*40 + 4*65 + 2*30 = 810, / 15 = 54.
  EXPECT_DOUBLE_EQ(weighted_tlx(r, paper_tlx_weights()), 54.0);
  // Temporal demand has weight 0: changing it leaves the paper's score unchanged.
  TlxRatings r2 = r;
  r2.values[2] = 100;
  EXPECT_DOUBLE_EQ(weighted_tlx(r2, paper_tlx_weights()), 54.0);
  // A participant's own tallies: all weight on frustration.
  const TlxWeights own{{0, 0, 0, 5, 5, 5}};
  EXPECT_DOUBLE_EQ(weighted_tlx(r, own), (40 + 65 + 30) / 3.0);
}

TEST(NasaTlx, RejectsWeightsNotSummingTo15OrOutOfRange) {
  const TlxRatings r{{50, 50, 50, 50, 50, 50}};
  EXPECT_THROW((void)weighted_tlx(r, TlxWeights{{5, 1, 0, 3, 4, 1}}), std::invalid_argument);
  EXPECT_THROW((void)weighted_tlx(r, TlxWeights{{6, 1, 0, 3, 3, 2}}), std::invalid_argument);
  EXPECT_THROW((void)weighted_tlx(r, TlxWeights{{-1, 2, 1, 4, 5, 4}}), std::invalid_argument);
  try {
    validate(TlxWeights{{5, 1, 0, 3, 4, 1}});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sum to 14"), std::string::npos) << e.what();
  }
}

TEST(NasaTlx, RejectsRatingsOutside0To100) {
  EXPECT_THROW((void)raw_tlx(TlxRatings{{50, 101, 50, 50, 50, 50}}), std::invalid_argument);
  try {
    (void)raw_tlx(TlxRatings{{50, 50, 50, 50, -5, 50}});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("effort"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace bodyfollow::stats
