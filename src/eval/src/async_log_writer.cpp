#include "bodyfollow/eval/async_log_writer.hpp"

#include <pthread.h>
#include <time.h>
#include <algorithm>
#include <chrono>
#include <cstring>

#include "bodyfollow/eval/log_format.hpp"

namespace bodyfollow::eval {
namespace {
// How long the writer sleeps when the ring is empty. Polling (instead of a wake-up per
// record) keeps the control thread's side free of system calls; at 500 Hz a period
// gathers five records into one write.
constexpr std::chrono::milliseconds kDrainPeriod{10};
// Largest single write of framed records.
constexpr std::size_t kBatchBytes = 256 * 1024;
}  // namespace

AsyncLogWriter::AsyncLogWriter(const std::filesystem::path& path, std::string_view meta_json,
                               std::size_t slots, std::size_t slot_bytes)
    : file_(path, meta_json),
      slot_bytes_(slot_bytes),
      slots_(slots),
      storage_(slots * slot_bytes),
      batch_(std::max<std::size_t>(kBatchBytes, kRecordHeaderBytes + slot_bytes)),
      thread_([this] { drain_loop(); }) {}

AsyncLogWriter::~AsyncLogWriter() {
  stop_.store(true, std::memory_order_release);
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
  head_.store(head + 1, std::memory_order_release);  // no wake-up call: the writer polls
  return true;
}

void AsyncLogWriter::drain_loop() {
  std::uint64_t tail = tail_.load(std::memory_order_relaxed);
  for (;;) {
    // Read stop before head: when stop is seen, head already holds the producer's last push.
    const bool stopping = stop_.load(std::memory_order_acquire);
    const std::uint64_t head = head_.load(std::memory_order_acquire);
    if (head == tail) {
      if (stopping) return;  // everything accepted is written
      std::this_thread::sleep_for(kDrainPeriod);
      continue;
    }
    // Frame every waiting record into one batch and write it with a single system call.
    // Records are released to the producer only once written, so a crash loses nothing
    // that a synchronous writer would have kept.
    std::size_t batch_bytes = 0;
    std::uint64_t batch_end = tail;
    for (; batch_end != head; ++batch_end) {
      const std::size_t index = batch_end % slots_.size();
      const Slot slot = slots_[index];
      if (batch_bytes + kRecordHeaderBytes + slot.length > batch_.size()) break;
      const std::span<const std::uint8_t> payload(storage_.data() + index * slot_bytes_,
                                                  slot.length);
      encode_record_header(slot.type, payload, batch_.data() + batch_bytes);
      std::memcpy(batch_.data() + batch_bytes + kRecordHeaderBytes, payload.data(), payload.size());
      batch_bytes += kRecordHeaderBytes + slot.length;
    }
    const std::uint64_t count = batch_end - tail;
    if (file_.append_encoded({batch_.data(), batch_bytes})) {
      written_.fetch_add(count, std::memory_order_relaxed);
    } else {
      write_errors_.fetch_add(count, std::memory_order_relaxed);
    }
    tail = batch_end;
    tail_.store(tail, std::memory_order_release);
  }
}

void AsyncLogWriter::flush() {
  const std::uint64_t target = head_.load(std::memory_order_acquire);
  while (tail_.load(std::memory_order_acquire) < target) std::this_thread::sleep_for(kDrainPeriod);
}

double AsyncLogWriter::writer_cpu_seconds() const {
  clockid_t clock;
  timespec ts{};
  if (pthread_getcpuclockid(const_cast<std::thread&>(thread_).native_handle(), &clock) != 0 ||
      clock_gettime(clock, &ts) != 0) {
    return 0.0;
  }
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

AsyncLogStats AsyncLogWriter::stats() const {
  return {head_.load(std::memory_order_acquire), dropped_.load(std::memory_order_relaxed),
          written_.load(std::memory_order_relaxed), write_errors_.load(std::memory_order_relaxed)};
}

}  // namespace bodyfollow::eval
