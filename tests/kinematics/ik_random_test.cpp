// The IK solver's own generator: fixed sequences (the same restarts on every platform).
#include <gtest/gtest.h>

#include "bodyfollow/kinematics/ik_random.hpp"

namespace bodyfollow::kinematics {
namespace {

TEST(IkRandom, MatchesAnIndependentXoshiro256StarStarSeededBySplitmix64) {
  // Reference values from a separate Python implementation of the published algorithms.
  IkRandom random(1);
  EXPECT_EQ(random.next(), 0xb3f2af6d0fc710c5ULL);
  EXPECT_EQ(random.next(), 0x853b559647364ceaULL);
  EXPECT_EQ(random.next(), 0x92f89756082a4514ULL);
  random.reseed(0);
  EXPECT_EQ(random.next(), 0x99ec5f36cb75f2b4ULL);
  EXPECT_EQ(random.next(), 0xbf6e1f784956452aULL);
}

TEST(IkRandom, ReseedRestartsTheSequence) {
  IkRandom a(42);
  const std::uint64_t first = a.next();
  (void)a.next();
  a.reseed(42);
  EXPECT_EQ(a.next(), first);
}

TEST(IkRandom, UniformStaysInItsRange) {
  IkRandom random(7);
  double lowest = 1.0;
  double highest = 0.0;
  for (int i = 0; i < 10000; ++i) {
    const double x = random.uniform(-1.5, 2.5);
    ASSERT_GE(x, -1.5);
    ASSERT_LT(x, 2.5);
    const double u = random.uniform01();
    lowest = std::min(lowest, u);
    highest = std::max(highest, u);
  }
  EXPECT_LT(lowest, 0.01);  // and covers it
  EXPECT_GT(highest, 0.99);
}

}  // namespace
}  // namespace bodyfollow::kinematics
