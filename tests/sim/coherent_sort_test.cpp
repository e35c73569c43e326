// The process's qsort_r (coherent_sort.hpp): the stable sort's result on every path (the last
// order confirmed, repaired, a fresh merge sort, the C library's), and MuJoCo's broadphase
// going through it with the simulation bit for bit as with the C library's sort.
#include "bodyfollow/sim/coherent_sort.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

#include "bodyfollow/sim/mujoco_robot.hpp"
#include "sim_test_support.hpp"

namespace bodyfollow::sim {
namespace {

// Elements of `size` bytes (at least 4): a small key in the first four bytes, so that many
// elements tie, and a distinct payload after it that shows whether ties kept their order.
struct Elements {
  std::size_t size;
  std::vector<unsigned char> bytes;
  std::size_t count() const { return bytes.size() / size; }
  std::int32_t key(std::size_t i) const {
    std::int32_t k;
    std::memcpy(&k, bytes.data() + i * size, 4);
    return k;
  }
};

Elements make_elements(std::size_t n, std::size_t size, int keys, std::mt19937& rng) {
  Elements e{size, std::vector<unsigned char>(n * size)};
  std::uniform_int_distribution<std::int32_t> key(0, keys - 1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t k = key(rng);
    std::memcpy(e.bytes.data() + i * size, &k, 4);
    for (std::size_t b = 4; b < size; ++b)
      e.bytes[i * size + b] = (i >> (8 * ((b - 4) % 4))) & 0xff;
  }
  return e;
}

// The comparison counts its calls through the context argument.
int compare_keys(const void* a, const void* b, void* calls) {
  ++*static_cast<long*>(calls);
  std::int32_t ka, kb;
  std::memcpy(&ka, a, 4);
  std::memcpy(&kb, b, 4);
  return (ka > kb) - (ka < kb);
}

// What any stable sort gives: std::stable_sort of the element indices, gathered.
std::vector<unsigned char> stable_reference(const Elements& e) {
  std::vector<std::size_t> order(e.count());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t i, std::size_t j) { return e.key(i) < e.key(j); });
  std::vector<unsigned char> out(e.bytes.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    std::memcpy(out.data() + k * e.size, e.bytes.data() + order[k] * e.size, e.size);
  }
  return out;
}

long sort_in_place(Elements& e) {
  long calls = 0;
  // qsort_r's base is declared non-null even for no elements (an empty vector's data() may be).
  unsigned char none = 0;
  ::qsort_r(e.bytes.empty() ? &none : e.bytes.data(), e.count(), e.size, compare_keys, &calls);
  return calls;
}

TEST(CoherentSort, GivesTheStableOrderForEveryLengthAndElementSize) {
  std::mt19937 rng(7);
  for (const std::size_t size : {4u, 8u, 12u, 16u, 24u}) {  // 24: over the limit, forwarded
    for (const std::size_t n : {0u, 1u, 2u, 3u, 7u, 8u, 9u, 17u, 100u, 1024u, 1025u, 3000u}) {
      Elements e = make_elements(n, size, 1 + static_cast<int>(n) / 4, rng);
      const auto expected = stable_reference(e);
      sort_in_place(e);
      EXPECT_EQ(e.bytes, expected) << "size " << size << ", " << n << " elements";
    }
  }
}

TEST(CoherentSort, ReusesTheLastOrderAndRepairsItWhenAFewElementsMoved) {
  std::mt19937 rng(11);
  const std::size_t n = 300;
  Elements input = make_elements(n, 8, 100, rng);

  Elements first = input;
  const auto before = coherent_sort_counters();
  sort_in_place(first);
  EXPECT_EQ(first.bytes, stable_reference(input));

  // The same input again: the cached order is confirmed with n - 1 comparisons.
  Elements again = input;
  const long confirm_calls = sort_in_place(again);
  EXPECT_EQ(again.bytes, stable_reference(input));
  EXPECT_EQ(confirm_calls, static_cast<long>(n - 1));

  // Three keys change: the cached order is repaired, still the stable result.
  Elements nudged = input;
  for (const std::size_t i : {5u, 150u, 299u}) {
    const std::int32_t k = nudged.key(i) + 3;
    std::memcpy(nudged.bytes.data() + i * 8, &k, 4);
  }
  Elements repaired = nudged;
  sort_in_place(repaired);
  EXPECT_EQ(repaired.bytes, stable_reference(nudged));

  // A new random list of the same length: the repair gives up, a merge sort runs.
  Elements fresh = make_elements(n, 8, 100, rng);
  const auto fresh_input = fresh;
  sort_in_place(fresh);
  EXPECT_EQ(fresh.bytes, stable_reference(fresh_input));

  const auto after = coherent_sort_counters();
  EXPECT_EQ(after.calls - before.calls, 4u);
  EXPECT_EQ(after.confirmed - before.confirmed, 1u);
  EXPECT_EQ(after.repaired - before.repaired, 1u);
  EXPECT_EQ(after.sorted - before.sorted, 2u);  // the first sort (a new length here) and fresh
}

TEST(CoherentSort, ForwardsLongListsAndLargeElementsToTheCLibrary) {
  std::mt19937 rng(13);
  const auto before = coherent_sort_counters();
  Elements long_list = make_elements(kCoherentSortMaxElements + 1, 8, 50, rng);
  Elements large = make_elements(10, kCoherentSortMaxElementSize + 4, 3, rng);
  const auto long_expected = stable_reference(long_list);
  const auto large_expected = stable_reference(large);
  sort_in_place(long_list);
  sort_in_place(large);
  EXPECT_EQ(long_list.bytes, long_expected);  // glibc's qsort_r is stable at these sizes
  EXPECT_EQ(large.bytes, large_expected);
  EXPECT_EQ(coherent_sort_counters().forwarded - before.forwarded, 2u);
}

// MuJoCo's broadphase calls this qsort_r (the counters move during steps), and the physics is
// bit for bit that with the C library's sort.
std::vector<double> step_cleaning_scene(int ticks) {
  MujocoRobot robot(testing::source_dir() / "models/scenes/cleaning.xml", SimConfig{});
  std::vector<double> trace;
  for (int k = 0; k < ticks; ++k) {
    robot.send_base_twist({0.2, 0.1, 0.3});  // the base drives: bodies pass each other
    robot.advance(0.01);
    const mjData& d = robot.data();
    trace.insert(trace.end(), d.qpos, d.qpos + robot.model().nq);  // robot, bottles, cloth
  }
  return trace;
}

TEST(CoherentSort, MujocoSortsThroughItAndSimulatesAsWithTheCLibrarysSort) {
  ASSERT_TRUE(coherent_sort_enabled());  // unless BODYFOLLOW_LIBC_SORT=1 is set for the test
  const auto before = coherent_sort_counters();
  const auto ours = step_cleaning_scene(150);
  const auto during = coherent_sort_counters();
  EXPECT_GT(during.confirmed + during.repaired - before.confirmed - before.repaired, 500u);

  set_coherent_sort_enabled(false);
  const auto libc = step_cleaning_scene(150);
  set_coherent_sort_enabled(true);
  EXPECT_GT(coherent_sort_counters().forwarded - during.forwarded, 500u);
  EXPECT_EQ(ours, libc);
}

}  // namespace
}  // namespace bodyfollow::sim
