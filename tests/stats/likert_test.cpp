// Likert summaries: median and IQR as R's quantile(type = 7), counts per level, range checks.
#include <gtest/gtest.h>

#include <stdexcept>

#include "bodyfollow/stats/likert.hpp"

namespace bodyfollow::stats {
namespace {

TEST(Likert, SummaryOfAKnownSample) {
  const std::vector<int> a{4, 5, 3, 4, 2, 5, 4, 1};
  const LikertSummary s = summarise_likert(a);
  EXPECT_EQ(s.n, 8u);
  // Sorted 1 2 3 4 4 4 5 5; type 7: q1 at h = 1.75 -> 2 + 0.75 = 2.75, median 4, q3 at h =
  // 5.25 -> 4 + 0.25 = 4.25.
  EXPECT_DOUBLE_EQ(s.median, 4.0);
  EXPECT_DOUBLE_EQ(s.q1, 2.75);
  EXPECT_DOUBLE_EQ(s.q3, 4.25);
  EXPECT_DOUBLE_EQ(s.iqr, 1.5);
  EXPECT_DOUBLE_EQ(s.mean, 3.5);
  EXPECT_EQ(s.counts, (std::vector<std::size_t>{1, 1, 1, 3, 2}));
}

TEST(Likert, OtherScalesAndErrors) {
  const std::vector<int> seven{7, 1, 4};
  const LikertSummary s = summarise_likert(seven, LikertScale{1, 7});
  EXPECT_EQ(s.counts.size(), 7u);
  EXPECT_DOUBLE_EQ(s.median, 4.0);
  EXPECT_THROW((void)summarise_likert(seven), std::invalid_argument);  // 7 > 5
  EXPECT_THROW((void)summarise_likert(std::vector<int>{}), std::invalid_argument);
  EXPECT_THROW((void)summarise_likert(seven, LikertScale{3, 3}), std::invalid_argument);
}

}  // namespace
}  // namespace bodyfollow::stats
