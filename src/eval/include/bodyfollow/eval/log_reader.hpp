#pragma once
// Reads a session log back, recovering every complete, intact record and saying where and
// why reading stopped (a cut-off tail after a crash is expected; corruption is reported).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace bodyfollow::eval {

struct LogRecord {
  std::uint16_t type = 0;
  std::vector<std::uint8_t> payload;
};

enum class LogEnd {
  clean,           // the file ends exactly after a complete record
  truncated,       // the last record is incomplete (the writer was killed mid-record)
  corrupt_record,  // a record's CRC or length field is wrong: nothing after it is trusted
};

struct LogContents {
  std::uint32_t format_version = 0;
  std::string meta_json;
  std::vector<LogRecord> records;
  LogEnd end = LogEnd::clean;
  std::uint64_t file_bytes = 0;
  std::uint64_t recovered_bytes = 0;  // header + intact records
  std::string end_detail;             // human-readable: where reading stopped and why
};

// Throws std::runtime_error naming the file when it is not a bodyfollow log at all (missing,
// wrong magic, unknown version, damaged header).
[[nodiscard]] LogContents read_log(const std::filesystem::path& path);
// The same, on bytes already in memory; `name` is used in error messages.
[[nodiscard]] LogContents parse_log(std::span<const std::uint8_t> bytes, std::string_view name);

// A record where it lies in the bytes being read (valid as long as they are).
struct LogRecordView {
  std::uint16_t type = 0;
  std::span<const std::uint8_t> payload;
};
// parse_log without the copies: hands every intact record, in order, to `on_record` and
// returns the rest of LogContents (`records` stays empty). For readers that decode each record
// at once (a 250 s trial's log has 25,000 records, 53 MB).
[[nodiscard]] LogContents scan_log(std::span<const std::uint8_t> bytes, std::string_view name,
                                   const std::function<void(const LogRecordView&)>& on_record);

[[nodiscard]] const char* to_string(LogEnd end);

// The whole file, read by its size in one call (a 250 s trial's log is about 50 MB). Throws
// std::runtime_error naming the file if it cannot be opened or read.
[[nodiscard]] std::vector<std::uint8_t> read_log_bytes(const std::filesystem::path& path);

}  // namespace bodyfollow::eval
