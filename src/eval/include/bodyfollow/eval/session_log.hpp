#pragma once
// Session logs of TickRecords: writing from the control loop (through the asynchronous
// writer, never blocking) and reading back with a recovery report.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "bodyfollow/eval/async_log_writer.hpp"
#include "bodyfollow/eval/log_reader.hpp"
#include "bodyfollow/eval/session_meta.hpp"
#include "bodyfollow/eval/tick_record.hpp"

namespace bodyfollow::eval {

class SessionWriter {
 public:
  // Creates the log (never overwrites); throws std::runtime_error naming the path.
  // `queue_ticks` records may wait for the writer thread (8 s at 500 Hz by default).
  SessionWriter(const std::filesystem::path& path, const SessionMeta& meta,
                std::size_t queue_ticks = 4096);
  // Real-time safe: encodes into a preallocated buffer and hands it to the ring; false (and
  // counted in stats().dropped) when the ring is full.
  bool write(const TickRecord& record) noexcept;
  void flush() { writer_.flush(); }
  [[nodiscard]] AsyncLogStats stats() const { return writer_.stats(); }
  [[nodiscard]] double writer_cpu_seconds() const { return writer_.writer_cpu_seconds(); }

 private:
  AsyncLogWriter writer_;
  std::vector<std::uint8_t> buffer_;
};

struct Session {
  SessionMeta meta;
  std::vector<TickRecord> ticks;
  std::uint32_t format_version = 0;
  LogEnd end = LogEnd::clean;
  std::string end_detail;
  std::uint64_t file_bytes = 0;
  std::uint64_t recovered_bytes = 0;
  std::uint64_t other_records = 0;  // records of other types (skipped)

  // "N complete records, M bytes of a partial record dropped" (or the corruption report).
  [[nodiscard]] std::string recovery_summary() const;
};

// Reads a session log. Throws std::runtime_error naming the file (and the byte offset) when
// it is not a log, its metadata is not valid, or an intact record does not decode.
[[nodiscard]] Session read_session(const std::filesystem::path& path);
// The same on bytes in memory; `name` appears in messages.
[[nodiscard]] Session parse_session(std::span<const std::uint8_t> bytes, std::string_view name);

}  // namespace bodyfollow::eval
