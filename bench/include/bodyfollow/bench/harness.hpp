#pragma once
// A small timing harness: many short batches, reported as median and percentiles, because
// these machines are shared and noisy. Benchmarks may read the clock; the real-time code
// they measure never does.
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <vector>

namespace bodyfollow::bench {

// Prevents the optimiser from discarding a computed value.
template <class T>
inline void keep(const T& value) {
  asm volatile("" : : "g"(&value) : "memory");
}

// Nanoseconds per call of `fn`, one sample per batch of `calls_per_batch` calls.
template <class Fn>
std::vector<double> sample_ns_per_call(Fn&& fn, int batches, int calls_per_batch) {
  std::vector<double> samples;
  samples.reserve(static_cast<std::size_t>(batches));
  for (int b = 0; b < batches; ++b) {
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < calls_per_batch; ++i) fn(i);
    const auto stop = std::chrono::steady_clock::now();
    samples.push_back(std::chrono::duration<double, std::nano>(stop - start).count() /
                      calls_per_batch);
  }
  return samples;
}

// The q-quantile (0..1) by nearest rank of a copy of the samples.
inline double quantile(std::vector<double> samples, double q) {
  if (samples.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(samples.size() - 1) + 0.5);
  std::nth_element(samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(k),
                   samples.end());
  return samples[k];
}

inline double median(const std::vector<double>& samples) { return quantile(samples, 0.5); }

}  // namespace bodyfollow::bench
