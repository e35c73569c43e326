#pragma once
// Writing the session log without ever blocking the control loop: the loop copies each record
// into a bounded single-producer/single-consumer ring (no lock, no allocation, no system call
// on the fast path), and a writer thread polls the ring and drains it into the LogFile. A full ring
// drops the record and counts it; the count is reported, never silent.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>
#include <thread>
#include <vector>

#include "bodyfollow/eval/log_file.hpp"

namespace bodyfollow::eval {

struct AsyncLogStats {
  std::uint64_t accepted = 0;  // records copied into the ring
  std::uint64_t dropped = 0;   // refused: ring full, or payload larger than a slot
  std::uint64_t written = 0;   // records the writer thread appended to the file
  std::uint64_t write_errors = 0;
};

class AsyncLogWriter {
 public:
  // `slots` records of at most `slot_bytes` payload each may wait in the ring.
  AsyncLogWriter(const std::filesystem::path& path, std::string_view meta_json,
                 std::size_t slots = 4096, std::size_t slot_bytes = 4096);
  ~AsyncLogWriter();  // drains everything accepted, then joins the writer thread
  AsyncLogWriter(const AsyncLogWriter&) = delete;
  AsyncLogWriter& operator=(const AsyncLogWriter&) = delete;

  // Real-time safe: copies the payload into the ring, or counts a drop. Call from one thread.
  bool try_write(std::uint16_t type, std::span<const std::uint8_t> payload) noexcept;

  // Blocks until every accepted record is in the file (for tests and orderly shutdown).
  void flush();
  [[nodiscard]] AsyncLogStats stats() const;
  // CPU time the writer thread has used so far (Linux thread CPU clock), for benchmarks.
  [[nodiscard]] double writer_cpu_seconds() const;

 private:
  struct Slot {
    std::uint16_t type = 0;
    std::uint32_t length = 0;
  };
  void drain_loop();

  LogFile file_;
  std::size_t slot_bytes_;
  std::vector<Slot> slots_;
  std::vector<std::uint8_t> storage_;  // slots × slot_bytes
  std::vector<std::uint8_t> batch_;    // the writer thread's framing buffer
  // head_: next slot the producer fills; tail_: next slot the consumer drains. Monotonic.
  alignas(64) std::atomic<std::uint64_t> head_{0};
  alignas(64) std::atomic<std::uint64_t> tail_{0};
  std::atomic<std::uint64_t> dropped_{0};
  std::atomic<std::uint64_t> written_{0};
  std::atomic<std::uint64_t> write_errors_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace bodyfollow::eval
