#include "bodyfollow/eval/log_file.hpp"

#include <fcntl.h>
#include <sys/uio.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "bodyfollow/eval/log_format.hpp"

namespace bodyfollow::eval {
namespace {

// Writes all of iov, retrying on short writes and EINTR.
bool write_fully(int fd, iovec* iov, int count) {
  while (count > 0) {
    const ssize_t n = ::writev(fd, iov, count);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    auto left = static_cast<std::size_t>(n);
    while (count > 0 && left >= iov->iov_len) {
      left -= iov->iov_len;
      ++iov;
      --count;
    }
    if (count > 0) {
      iov->iov_base = static_cast<std::uint8_t*>(iov->iov_base) + left;
      iov->iov_len -= left;
    }
  }
  return true;
}

}  // namespace

LogFile::LogFile(const std::filesystem::path& path, std::string_view meta_json) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw std::runtime_error("cannot create session log '" + path.string() +
                             "': " + std::strerror(errno));
  }
  std::vector<std::uint8_t> header(kLogMagic.size() + 8 + meta_json.size() + 4);
  std::memcpy(header.data(), kLogMagic.data(), kLogMagic.size());
  put_u32(header.data() + 8, kLogFormatVersion);
  put_u32(header.data() + 12, static_cast<std::uint32_t>(meta_json.size()));
  std::memcpy(header.data() + 16, meta_json.data(), meta_json.size());
  const auto* meta = reinterpret_cast<const std::uint8_t*>(meta_json.data());
  put_u32(header.data() + 16 + meta_json.size(), crc32({meta, meta_json.size()}));
  iovec iov{header.data(), header.size()};
  if (!write_fully(fd_, &iov, 1)) {
    const std::string reason = std::strerror(errno);
    ::close(fd_);
    throw std::runtime_error("cannot write session log header to '" + path.string() +
                             "': " + reason);
  }
  bytes_ = header.size();
}

LogFile::~LogFile() {
  if (fd_ >= 0) ::close(fd_);
}

bool LogFile::append(std::uint16_t type, std::span<const std::uint8_t> payload) {
  if (payload.size() > kMaxRecordPayload) return false;
  std::uint8_t head[kRecordHeaderBytes];
  encode_record_header(type, payload, head);
  iovec iov[2] = {{head, sizeof head}, {const_cast<std::uint8_t*>(payload.data()), payload.size()}};
  if (!write_fully(fd_, iov, payload.empty() ? 1 : 2)) return false;
  bytes_ += sizeof head + payload.size();
  return true;
}

bool LogFile::append_encoded(std::span<const std::uint8_t> records) {
  iovec iov{const_cast<std::uint8_t*>(records.data()), records.size()};
  if (!write_fully(fd_, &iov, 1)) return false;
  bytes_ += records.size();
  return true;
}

void LogFile::sync() {
  ::fsync(fd_);
}

}  // namespace bodyfollow::eval
