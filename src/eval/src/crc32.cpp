#include <zlib.h>

#include "bodyfollow/eval/log_format.hpp"

namespace bodyfollow::eval {

// zlib's CRC-32 is the same code (IEEE 802.3, reflected; a running value chains as ours did)
// and processes several bytes per step: the byte-at-a-time table it replaced cost 1.5 % of a
// cleaning trial (every record is checked when written and again when read back).
std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc) {
  // Nothing to add (zlib would answer a null buffer, as an empty span may have, with 0).
  if (bytes.empty()) return crc;
  // crc32_z takes a size_t length (zlib >= 1.2.9; Debian 12 has 1.2.13).
  return static_cast<std::uint32_t>(crc32_z(crc, bytes.data(), bytes.size()));
}

}  // namespace bodyfollow::eval
