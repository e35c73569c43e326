#include <zlib.h>

#include <algorithm>
#include <limits>

#include "bodyfollow/eval/log_format.hpp"

namespace bodyfollow::eval {

// zlib's CRC-32 is the same code (IEEE 802.3, reflected; a running value chains as ours did)
// and processes several bytes per step: the byte-at-a-time table it replaced cost 1.5 % of a
// cleaning trial (every record is checked when written and again when read back).
std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc) {
  // Nothing to add (zlib would answer a null buffer, as an empty span may have, with 0).
  if (bytes.empty()) return crc;
  uLong value = crc;
  const std::uint8_t* data = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {  // zlib takes at most a uInt per call
    const auto n = static_cast<uInt>(std::min<std::size_t>(left, std::numeric_limits<uInt>::max()));
    value = ::crc32(value, data, n);
    data += n;
    left -= n;
  }
  return static_cast<std::uint32_t>(value);
}

}  // namespace bodyfollow::eval
