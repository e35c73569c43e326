#pragma once
// The IK solver's own random numbers: xoshiro256** (Blackman and Vigna) seeded through
// splitmix64. Written here rather than taken from <random> so that the same seed gives the
// same restarts, bit for bit, with every compiler and standard library (the standard
// distributions are implementation-defined), and so that nothing touches global state.
#include <cstdint>

namespace bodyfollow::kinematics {

class IkRandom {
 public:
  explicit IkRandom(std::uint64_t seed = 1) { reseed(seed); }

  // Restarts the sequence: the same seed always gives the same numbers.
  void reseed(std::uint64_t seed) {
    std::uint64_t x = seed;
    for (std::uint64_t& word : state_) word = splitmix64(x);
  }

  [[nodiscard]] std::uint64_t next() {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  // Uniform in [0, 1): the top 53 bits as a double, exactly representable.
  [[nodiscard]] double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  [[nodiscard]] double uniform(double lower, double upper) {
    return lower + (upper - lower) * uniform01();
  }

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static constexpr std::uint64_t splitmix64(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  std::uint64_t state_[4] = {};
};

}  // namespace bodyfollow::kinematics
