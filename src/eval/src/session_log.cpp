#include "bodyfollow/eval/session_log.hpp"

#include <stdexcept>

#include "bodyfollow/eval/log_format.hpp"

namespace bodyfollow::eval {

SessionWriter::SessionWriter(const std::filesystem::path& path, const SessionMeta& meta,
                             std::size_t queue_ticks)
    : writer_(path, to_json(meta), queue_ticks, tick_payload_bytes()),
      buffer_(tick_payload_bytes()) {}

bool SessionWriter::write(const TickRecord& record) noexcept {
  const std::size_t n = encode_tick(record, buffer_);
  return writer_.try_write(kTickRecordType, {buffer_.data(), n});
}

std::string Session::recovery_summary() const {
  const std::uint64_t dropped = file_bytes - recovered_bytes;
  std::string s = std::to_string(ticks.size()) + " complete records";
  if (other_records > 0) s += " (+" + std::to_string(other_records) + " of other types)";
  switch (end) {
    case LogEnd::clean:
      s += ", clean end";
      break;
    case LogEnd::truncated:
      s += ", " + std::to_string(dropped) + " bytes of a partial record dropped";
      break;
    case LogEnd::corrupt_record:
      s += ", " + std::to_string(dropped) + " bytes dropped from a corrupt record on (" +
           end_detail + ")";
      break;
  }
  return s;
}

Session parse_session(std::span<const std::uint8_t> bytes, std::string_view name) {
  Session s;
  // Every record but the header is about a tick's size: reserve once instead of regrowing.
  s.ticks.reserve(bytes.size() / (kRecordHeaderBytes + tick_payload_bytes()) + 1);
  // The ticks are decoded where they lie in `bytes` (most of a log is ticks).
  const LogContents log = scan_log(bytes, name, [&](const LogRecordView& record) {
    if (record.type != kTickRecordType) {
      ++s.other_records;
      return;
    }
    TickRecord& tick = s.ticks.emplace_back();
    const DecodeResult r = decode_tick(record.payload, tick);
    if (r.error != DecodeError::none) {
      const auto offset =
          static_cast<std::uint64_t>(record.payload.data() - bytes.data()) - kRecordHeaderBytes;
      throw std::runtime_error(
          std::string(name) + ": record " + std::to_string(s.ticks.size() - 1) + " at byte " +
          std::to_string(offset) + ": " + to_string(r.error) + " (version " +
          std::to_string(r.version) + ", payload byte " + std::to_string(r.offset) +
          ", this build reads version " + std::to_string(kTickPayloadVersion) + ")");
    }
  });
  s.meta = meta_from_json(log.meta_json, name);
  s.format_version = log.format_version;
  s.end = log.end;
  s.end_detail = log.end_detail;
  s.file_bytes = log.file_bytes;
  s.recovered_bytes = log.recovered_bytes;
  return s;
}

Session read_session(const std::filesystem::path& path) {
  return parse_session(read_log_bytes(path), path.string());
}

}  // namespace bodyfollow::eval
