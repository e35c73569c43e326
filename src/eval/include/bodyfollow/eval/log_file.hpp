#pragma once
// Appends framed records to a session log file (format in log_format.hpp). Each record goes
// out in one write(2), so a killed process leaves at most the last record partial.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>

namespace bodyfollow::eval {

class LogFile {
 public:
  // Creates `path` (never overwrites: an existing file is an error, so no log is lost) and
  // writes the header with `meta_json` (trial metadata). Throws std::runtime_error naming the
  // path and the system's reason.
  LogFile(const std::filesystem::path& path, std::string_view meta_json);
  ~LogFile();
  LogFile(const LogFile&) = delete;
  LogFile& operator=(const LogFile&) = delete;

  // Appends one record; returns false (and keeps the file usable) if the write failed, e.g.
  // disk full. Payloads above kMaxRecordPayload are refused.
  [[nodiscard]] bool append(std::uint16_t type, std::span<const std::uint8_t> payload);
  // Appends already framed records (encode_record_header + payload, back to back) in one
  // write; used by the asynchronous writer to batch. Returns false if the write failed.
  [[nodiscard]] bool append_encoded(std::span<const std::uint8_t> records);
  // Flushes to stable storage (fsync); not needed for crash safety against kill -9.
  void sync();

  [[nodiscard]] std::uint64_t bytes_written() const { return bytes_; }

 private:
  int fd_ = -1;
  std::uint64_t bytes_ = 0;
};

}  // namespace bodyfollow::eval
