#include "bodyfollow/eval/log_reader.hpp"

#include <cstring>
#include <fstream>
#include <stdexcept>

#include "bodyfollow/eval/log_format.hpp"

namespace bodyfollow::eval {

const char* to_string(LogEnd end) {
  switch (end) {
    case LogEnd::clean:
      return "clean";
    case LogEnd::truncated:
      return "truncated";
    case LogEnd::corrupt_record:
      return "corrupt_record";
  }
  return "?";
}

std::vector<std::uint8_t> read_log_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw std::runtime_error("cannot open session log '" + path.string() + "'");
  const std::streamoff size = in.tellg();
  if (size < 0) throw std::runtime_error("cannot read session log '" + path.string() + "'");
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(bytes.data()), size)) {
    throw std::runtime_error("cannot read session log '" + path.string() + "'");
  }
  return bytes;
}

LogContents read_log(const std::filesystem::path& path) {
  return parse_log(read_log_bytes(path), path.string());
}

LogContents parse_log(std::span<const std::uint8_t> bytes, std::string_view name) {
  std::vector<LogRecord> records;
  LogContents log = scan_log(bytes, name, [&records](const LogRecordView& record) {
    records.push_back({record.type, {record.payload.begin(), record.payload.end()}});
  });
  log.records = std::move(records);
  return log;
}

LogContents scan_log(std::span<const std::uint8_t> bytes, std::string_view name,
                     const std::function<void(const LogRecordView&)>& on_record) {
  const std::string where = "session log '" + std::string(name) + "'";
  if (bytes.size() < 16 || std::memcmp(bytes.data(), kLogMagic.data(), kLogMagic.size()) != 0) {
    throw std::runtime_error(where + " is not a bodyfollow log (bad magic)");
  }
  LogContents log;
  log.file_bytes = bytes.size();
  log.format_version = get_u32(bytes.data() + 8);
  if (log.format_version != kLogFormatVersion) {
    throw std::runtime_error(where + " has format version " + std::to_string(log.format_version) +
                             "; this build reads version " + std::to_string(kLogFormatVersion));
  }
  const std::uint32_t meta_length = get_u32(bytes.data() + 12);
  if (meta_length > bytes.size() - 16 || bytes.size() - 16 - meta_length < 4) {
    throw std::runtime_error(where + " has a truncated header");
  }
  const std::uint8_t* meta = bytes.data() + 16;
  if (crc32({meta, meta_length}) != get_u32(meta + meta_length)) {
    throw std::runtime_error(where + " has a damaged header (CRC mismatch)");
  }
  log.meta_json.assign(reinterpret_cast<const char*>(meta), meta_length);

  std::size_t offset = 16 + meta_length + 4;
  std::size_t count = 0;
  log.recovered_bytes = offset;
  const auto stop = [&](LogEnd end, const std::string& why) {
    log.end = end;
    log.end_detail =
        why + " at byte " + std::to_string(offset) + " after " + std::to_string(count) + " records";
  };
  while (offset < bytes.size()) {
    if (bytes.size() - offset < kRecordHeaderBytes) {
      stop(LogEnd::truncated, "partial record header");
      break;
    }
    const std::uint8_t* head = bytes.data() + offset;
    const std::uint32_t length = get_u32(head);
    const std::uint16_t type = get_u16(head + 4);
    if (length > kMaxRecordPayload || get_u16(head + 6) != 0) {
      stop(LogEnd::corrupt_record, "implausible record header");
      break;
    }
    if (bytes.size() - offset - kRecordHeaderBytes < length) {
      stop(LogEnd::truncated, "partial record payload");
      break;
    }
    const std::span<const std::uint8_t> payload(head + kRecordHeaderBytes, length);
    if (record_crc(type, payload) != get_u32(head + 8)) {
      stop(LogEnd::corrupt_record, "record CRC mismatch");
      break;
    }
    on_record({type, payload});
    ++count;
    offset += kRecordHeaderBytes + length;
    log.recovered_bytes = offset;
  }
  if (log.end == LogEnd::clean) {
    log.end_detail = "clean end after " + std::to_string(count) + " records";
  }
  return log;
}

}  // namespace bodyfollow::eval
