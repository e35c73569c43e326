#include "bodyfollow/eval/async_log_writer.hpp"

#include <chrono>
#include <cstring>

namespace bodyfollow::eval {

AsyncLogWriter::AsyncLogWriter(const std::filesystem::path& path, std::string_view meta_json,
                               std::size_t slots, std::size_t slot_bytes)
    : file_(path, meta_json),
      slot_bytes_(slot_bytes),
      slots_(slots),
      storage_(slots * slot_bytes),
      thread_([this] { drain_loop(); }) {}

AsyncLogWriter::~AsyncLogWriter() {
  stop_.store(true, std::memory_order_release);
  signal_.fetch_add(1, std::memory_order_release);
  signal_.notify_one();
  thread_.join();
}

bool AsyncLogWriter::try_write(std::uint16_t type, std::span<const std::uint8_t> payload) noexcept {
  const std::uint64_t head = head_.load(std::memory_order_relaxed);
  const std::uint64_t tail = tail_.load(std::memory_order_acquire);
  if (head - tail >= slots_.size() || payload.size() > slot_bytes_) {
    dropped_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  const std::size_t index = head % slots_.size();
  std::memcpy(storage_.data() + index * slot_bytes_, payload.data(), payload.size());
  slots_[index] = {type, static_cast<std::uint32_t>(payload.size())};
  head_.store(head + 1, std::memory_order_release);
  signal_.fetch_add(1, std::memory_order_release);
  signal_.notify_one();  // no system call unless the writer thread is asleep
  return true;
}

void AsyncLogWriter::drain_loop() {
  std::uint64_t tail = tail_.load(std::memory_order_relaxed);
  for (;;) {
    // Read the signal before head and stop: a push or a stop after this load changes the
    // signal, so the wait below cannot miss it.
    const std::uint64_t signal = signal_.load(std::memory_order_acquire);
    const std::uint64_t head = head_.load(std::memory_order_acquire);
    if (head == tail) {
      if (stop_.load(std::memory_order_acquire)) return;  // everything accepted is written
      signal_.wait(signal, std::memory_order_acquire);
      continue;
    }
    for (; tail != head; ++tail) {
      const std::size_t index = tail % slots_.size();
      const Slot slot = slots_[index];
      const std::span<const std::uint8_t> payload(storage_.data() + index * slot_bytes_,
                                                  slot.length);
      if (file_.append(slot.type, payload)) {
        written_.fetch_add(1, std::memory_order_relaxed);
      } else {
        write_errors_.fetch_add(1, std::memory_order_relaxed);
      }
      tail_.store(tail + 1, std::memory_order_release);
    }
    tail_.notify_all();
  }
}

void AsyncLogWriter::flush() {
  const std::uint64_t target = head_.load(std::memory_order_acquire);
  for (std::uint64_t tail = tail_.load(std::memory_order_acquire); tail < target;
       tail = tail_.load(std::memory_order_acquire)) {
    tail_.wait(tail, std::memory_order_acquire);
  }
}

AsyncLogStats AsyncLogWriter::stats() const {
  return {head_.load(std::memory_order_acquire), dropped_.load(std::memory_order_relaxed),
          written_.load(std::memory_order_relaxed), write_errors_.load(std::memory_order_relaxed)};
}

}  // namespace bodyfollow::eval
