#include "bodyfollow/sim/coherent_sort.hpp"

#include <dlfcn.h>

#include <atomic>
#include <cstdlib>
#include <cstring>

namespace bodyfollow::sim {
namespace {

using Compare = int (*)(const void*, const void*, void*);
using QsortR = void (*)(void*, std::size_t, std::size_t, Compare, void*);

constexpr std::size_t kSlots = 4;  // MuJoCo sorts two kinds of list; room for a few more
using Index = std::uint32_t;

// The order returned for the last list of one length, element size and comparison.
struct Slot {
  Compare compare;
  std::size_t count;
  std::size_t size;
  std::uint64_t last_use;
  Index order[kCoherentSortMaxElements];
};

// Plain zero-initialised data, so that the thread_local needs no constructor call.
struct ThreadState {
  Slot slots[kSlots];
  Index order[kCoherentSortMaxElements];
  Index scratch[kCoherentSortMaxElements];
  unsigned char sorted[kCoherentSortMaxElements * kCoherentSortMaxElementSize];
  std::uint64_t clock;
  CoherentSortCounters counters;
};

thread_local ThreadState state;

// Element i before element j in the stable order: the comparison, then the input position.
// This strict total order makes every sort below return the one stable result.
struct StableLess {
  const unsigned char* base;
  std::size_t size;
  Compare compare;
  void* arg;
  bool operator()(Index i, Index j) const {
    const int c = compare(base + i * size, base + j * size, arg);
    return c < 0 || (c == 0 && i < j);
  }
};

// Insertion sort of order[0, n), giving up (false) after `max_moves` element moves: cheap on
// an order that is nearly right, and bounded on one that is not.
// order[0, first) is already sorted.
bool insertion_sort(Index* order, std::size_t n, const StableLess& less, std::size_t max_moves,
                    std::size_t first = 1) {
  std::size_t moves = 0;
  for (std::size_t i = first; i < n; ++i) {
    const Index v = order[i];
    std::size_t j = i;
    while (j > 0 && less(v, order[j - 1])) {
      order[j] = order[j - 1];
      --j;
      if (++moves > max_moves) {
        order[j] = v;  // keep order a permutation
        return false;
      }
    }
    order[j] = v;
  }
  return true;
}

// Bottom-up merge sort of order[0, n) through scratch: short runs by insertion first.
void merge_sort(Index* order, Index* scratch, std::size_t n, const StableLess& less) {
  constexpr std::size_t kRun = 8;
  for (std::size_t lo = 0; lo < n; lo += kRun) {
    const std::size_t len = n - lo < kRun ? n - lo : kRun;
    (void)insertion_sort(order + lo, len, less, kRun * kRun);
  }
  Index* from = order;
  Index* to = scratch;
  for (std::size_t width = kRun; width < n; width *= 2) {
    for (std::size_t lo = 0; lo < n; lo += 2 * width) {
      const std::size_t mid = lo + width < n ? lo + width : n;
      const std::size_t hi = lo + 2 * width < n ? lo + 2 * width : n;
      std::size_t i = lo, j = mid, k = lo;
      while (i < mid && j < hi) to[k++] = less(from[j], from[i]) ? from[j++] : from[i++];
      while (i < mid) to[k++] = from[i++];
      while (j < hi) to[k++] = from[j++];
    }
    Index* t = from;
    from = to;
    to = t;
  }
  if (from != order) std::memcpy(order, from, n * sizeof(Index));
}

// base[k] = old base[order[k]], through the thread's buffer; fixed-size copies for the
// sizes MuJoCo sorts.
template <std::size_t Size>
void gather_fixed(unsigned char* base, const Index* order, std::size_t n, unsigned char* out) {
  for (std::size_t k = 0; k < n; ++k) std::memcpy(out + k * Size, base + order[k] * Size, Size);
  std::memcpy(base, out, n * Size);
}

void gather(unsigned char* base, std::size_t size, const Index* order, std::size_t n,
            unsigned char* out) {
  switch (size) {
    case 4:
      return gather_fixed<4>(base, order, n, out);
    case 8:
      return gather_fixed<8>(base, order, n, out);
    case 16:
      return gather_fixed<16>(base, order, n, out);
    default:
      for (std::size_t k = 0; k < n; ++k) {
        std::memcpy(out + k * size, base + order[k] * size, size);
      }
      std::memcpy(base, out, n * size);
  }
}

Slot& slot_for(ThreadState& s, Compare compare, std::size_t n, std::size_t size, bool& found) {
  Slot* oldest = &s.slots[0];
  for (Slot& slot : s.slots) {
    if (slot.compare == compare && slot.count == n && slot.size == size) {
      found = true;
      return slot;
    }
    if (slot.last_use < oldest->last_use) oldest = &slot;
  }
  found = false;
  oldest->compare = compare;
  oldest->count = n;
  oldest->size = size;
  return *oldest;
}

QsortR libc_qsort_r() {
  static const QsortR next = reinterpret_cast<QsortR>(dlsym(RTLD_NEXT, "qsort_r"));
  return next;
}

bool read_enabled() {
  const char* v = std::getenv("BODYFOLLOW_LIBC_SORT");
  return !(v != nullptr && std::strcmp(v, "1") == 0);
}

void coherent_qsort_r(void* base, std::size_t n, std::size_t size, Compare compare, void* arg) {
  ThreadState& s = state;
  ++s.counters.calls;
  auto* bytes = static_cast<unsigned char*>(base);
  const StableLess less{bytes, size, compare, arg};
  bool found = false;
  Slot& slot = slot_for(s, compare, n, size, found);
  bool done = false;
  if (found) {
    std::memcpy(s.order, slot.order, n * sizeof(Index));
    // The first element out of order; the insertion sort starts there.
    std::size_t k = 1;
    while (k < n && !less(s.order[k], s.order[k - 1])) ++k;
    if (k == n) {
      ++s.counters.confirmed;
      done = true;
    } else if (insertion_sort(s.order, n, less, 2 * n, k)) {
      ++s.counters.repaired;
      done = true;
    }
  }
  if (!done) {
    ++s.counters.sorted;
    for (std::size_t k = 0; k < n; ++k) s.order[k] = static_cast<Index>(k);
    merge_sort(s.order, s.scratch, n, less);
  }
  slot.last_use = ++s.clock;
  std::memcpy(slot.order, s.order, n * sizeof(Index));
  gather(bytes, size, s.order, n, s.sorted);
}

std::atomic<bool>& enabled_flag() {
  static std::atomic<bool> enabled{read_enabled()};
  return enabled;
}

}  // namespace

CoherentSortCounters coherent_sort_counters() {
  return state.counters;
}

bool coherent_sort_enabled() {
  return enabled_flag().load(std::memory_order_relaxed);
}

void set_coherent_sort_enabled(bool enabled) {
  enabled_flag().store(enabled, std::memory_order_relaxed);
}

}  // namespace bodyfollow::sim

// The C library's name and signature (glibc's qsort_r: the context is the comparison's third
// argument). Defined in the executable, it is the one every shared library's call binds to.
extern "C" void qsort_r(void* base, std::size_t n, std::size_t size,
                        int (*compare)(const void*, const void*, void*), void* arg) {
  using namespace bodyfollow::sim;
  if (n < 2 || size == 0) return;
  if (n > kCoherentSortMaxElements || size > kCoherentSortMaxElementSize ||
      !coherent_sort_enabled()) {
    ++state.counters.calls;
    ++state.counters.forwarded;
    libc_qsort_r()(base, n, size, compare, arg);
    return;
  }
  coherent_qsort_r(base, n, size, compare, arg);
}
