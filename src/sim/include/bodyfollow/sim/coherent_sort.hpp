#pragma once
// The process's qsort_r, made cheap for a sort repeated every physics step.
//
// MuJoCo 2.2's collision broadphase sorts twice in every mj_step, through the C library's
// qsort_r: the ends of the bodies' bounding boxes along one axis, then the candidate body
// pairs (on the cleaning scene about 110 and 300 elements). From one step to the next both
// lists arrive in nearly the same order and sort nearly the same way, yet a merge sort makes
// its n log n comparisons, each an indirect call, every time: about a tenth of a cleaning
// trial's time.
//
// This file defines qsort_r for every program that links bodyfollow::sim (a definition in the
// executable takes precedence over the C library's for every shared library, MuJoCo
// included). It is a stable sort that first tries the order it returned for the last list of
// the same length, element size and comparison function: n - 1 comparisons confirm it when
// nothing moved, an insertion sort repairs it when a few elements did, and a merge sort runs
// when neither holds. Equal elements keep their input order, as in glibc's qsort_r, which
// is a stable merge sort at these sizes; a stable sort's result is unique, so MuJoCo
// computes bit for bit what it computed with glibc's (and would with any C library, stable
// or not).
//
// It allocates nothing (glibc's mallocs its buffer above 1 KB): each thread keeps fixed
// buffers. Lists longer than kCoherentSortMaxElements or elements larger than
// kCoherentSortMaxElementSize go to the C library's qsort_r, as does everything when the
// environment sets BODYFOLLOW_LIBC_SORT=1 (read once, at the first call) or a program calls
// set_coherent_sort_enabled(false): for measuring and comparing the two side by side.
#include <cstddef>
#include <cstdint>

namespace bodyfollow::sim {

inline constexpr std::size_t kCoherentSortMaxElements = 1024;
inline constexpr std::size_t kCoherentSortMaxElementSize = 16;

// What this thread's qsort_r calls did, for benchmarks and tests.
struct CoherentSortCounters {
  std::uint64_t calls = 0;      // every call with two or more elements
  std::uint64_t confirmed = 0;  // the last order held: n - 1 comparisons
  std::uint64_t repaired = 0;   // the last order, fixed by a bounded insertion sort
  std::uint64_t sorted = 0;     // a merge sort from the input order
  std::uint64_t forwarded = 0;  // handed to the C library
};

[[nodiscard]] CoherentSortCounters coherent_sort_counters();

// True unless BODYFOLLOW_LIBC_SORT=1 or set_coherent_sort_enabled(false) sends every call to
// the C library.
[[nodiscard]] bool coherent_sort_enabled();
void set_coherent_sort_enabled(bool enabled);

}  // namespace bodyfollow::sim
