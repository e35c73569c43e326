#pragma once
// A latest-value mailbox between one producer and one consumer (triple buffering).
//
// The producer writes into its own slot and publishes it with one atomic exchange; the
// consumer takes the newest published slot with another. Neither ever waits for the other,
// and after construction nothing allocates as long as T's copy assignment reuses its storage
// (DisplaySnapshot does once its camera buffer has the capacity: see reserve_each()).
// Intermediate values the consumer did not take are dropped: it always sees the latest.
#include <array>
#include <atomic>
#include <cstdint>

namespace bodyfollow::gui {

template <class T>
class TripleBuffer {
 public:
  explicit TripleBuffer(const T& initial = T{}) : slots_{initial, initial, initial} {}

  // Before the threads start: prepares every slot (e.g. reserves buffers).
  template <class Fn>
  void reserve_each(Fn&& fn) {
    for (T& slot : slots_) fn(slot);
  }

  // Producer: copies value into the back slot and publishes it. Wait-free.
  void publish(const T& value) {
    slots_[back_] = value;
    const std::uint8_t previous =
        middle_.exchange(static_cast<std::uint8_t>(back_ | kFresh), std::memory_order_acq_rel);
    back_ = previous & kIndex;
  }

  // Consumer: the newest published value if one arrived since the last call, else nullptr.
  // The pointer stays valid until the next take(). Wait-free.
  [[nodiscard]] const T* take() {
    if ((middle_.load(std::memory_order_acquire) & kFresh) == 0) return nullptr;
    const std::uint8_t previous = middle_.exchange(front_, std::memory_order_acq_rel);
    front_ = previous & kIndex;
    return &slots_[front_];
  }

  // Consumer: the value last taken (the initial value before any take()).
  [[nodiscard]] const T& current() const { return slots_[front_]; }

 private:
  static constexpr std::uint8_t kFresh = 0x4;
  static constexpr std::uint8_t kIndex = 0x3;
  std::array<T, 3> slots_;
  std::uint8_t back_ = 0;   // producer-owned
  std::uint8_t front_ = 1;  // consumer-owned
  std::atomic<std::uint8_t> middle_{2};
};

}  // namespace bodyfollow::gui
