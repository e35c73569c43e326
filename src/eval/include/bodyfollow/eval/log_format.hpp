#pragma once
// The session log's on-disk format: append-only framed records, each with its own CRC, so a
// log cut off at any byte (kill -9, power loss after the page cache was flushed) reads back
// as every complete record before the cut, and a corrupted record is never accepted.
//
//   file   := header record*
//   header := magic "BFLOG\r\n\x1a" (8 bytes) | format_version u32 | meta_length u32 |
//             meta (UTF-8 JSON, meta_length bytes) | crc32(meta) u32
//   record := payload_length u32 | type u16 | reserved u16 (0) | crc32(type, payload) u32 |
//             payload (payload_length bytes)
//
// All integers little-endian. The CRC is CRC-32 (IEEE 802.3, reflected, as zlib's crc32)
// over the 2 type bytes followed by the payload. docs/measures.md documents the payloads.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace bodyfollow::eval {

inline constexpr std::array<std::uint8_t, 8> kLogMagic{'B', 'F', 'L', 'O', 'G', '\r', '\n', 0x1a};
inline constexpr std::uint32_t kLogFormatVersion = 1;
inline constexpr std::size_t kRecordHeaderBytes = 12;
// Largest payload accepted; a length above it marks a corrupt record, not a huge one.
inline constexpr std::uint32_t kMaxRecordPayload = 1u << 20;

// CRC-32 (IEEE), continuing from `crc` (start with 0).
[[nodiscard]] std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc = 0);

inline void put_u16(std::uint8_t* out, std::uint16_t v) {
  out[0] = static_cast<std::uint8_t>(v);
  out[1] = static_cast<std::uint8_t>(v >> 8);
}
inline void put_u32(std::uint8_t* out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
[[nodiscard]] inline std::uint16_t get_u16(const std::uint8_t* in) {
  return static_cast<std::uint16_t>(in[0] | (in[1] << 8));
}
[[nodiscard]] inline std::uint32_t get_u32(const std::uint8_t* in) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(in[i]) << (8 * i);
  return v;
}

// The record CRC: over the type (2 bytes, little-endian) then the payload.
[[nodiscard]] inline std::uint32_t record_crc(std::uint16_t type,
                                              std::span<const std::uint8_t> payload) {
  std::uint8_t t[2];
  put_u16(t, type);
  return crc32(payload, crc32(t));
}

// Writes the 12-byte record header for `payload` into `out`.
inline void encode_record_header(std::uint16_t type, std::span<const std::uint8_t> payload,
                                 std::uint8_t* out) {
  put_u32(out, static_cast<std::uint32_t>(payload.size()));
  put_u16(out + 4, type);
  put_u16(out + 6, 0);
  put_u32(out + 8, record_crc(type, payload));
}

}  // namespace bodyfollow::eval
