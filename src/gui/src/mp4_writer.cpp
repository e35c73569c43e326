#include "bodyfollow/gui/mp4_writer.hpp"

#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <vector>

extern char** environ;

namespace bodyfollow::gui {

std::filesystem::path find_program(const std::string& name) {
  if (name.find('/') != std::string::npos) {
    return ::access(name.c_str(), X_OK) == 0 ? std::filesystem::path(name)
                                             : std::filesystem::path();
  }
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const std::filesystem::path candidate = std::filesystem::path(dir) / name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

Mp4Writer::Mp4Writer(const std::filesystem::path& path, const Mp4Options& options)
    : options_(options), path_(path) {
  const std::filesystem::path ffmpeg = find_program(options.ffmpeg);
  if (ffmpeg.empty()) {
    throw std::runtime_error("MP4: '" + options.ffmpeg +
                             "' not found on PATH; install ffmpeg (Debian: apt-get install "
                             "ffmpeg) to write " +
                             path.string());
  }
  const std::string size = std::to_string(options.width) + "x" + std::to_string(options.height);
  std::ostringstream rate;
  rate << options.frames_per_second;
  std::vector<std::string> args{
      ffmpeg.string(), "-hide_banner", "-loglevel", "error", "-y",   "-f",
      "rawvideo",      "-pix_fmt",     "bgr0",      "-s",    size,   "-r",
      rate.str(),      "-i",           "-",         "-an",   "-c:v", options.codec};
  if (options.codec == "libx264") {
    args.insert(args.end(), {"-preset", "veryfast", "-crf", std::to_string(options.crf)});
  } else {
    args.insert(args.end(), {"-q:v", "4"});
  }
  args.insert(args.end(), {"-pix_fmt", "yuv420p", "-movflags", "+faststart", path.string()});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  // A socket pair rather than a pipe: send(MSG_NOSIGNAL) reports a dead ffmpeg as EPIPE
  // instead of killing this process with SIGPIPE, without touching process-wide signals.
  int sv[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) {
    throw std::runtime_error(std::string("MP4: socketpair: ") + std::strerror(errno));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, sv[1], STDIN_FILENO);
  pid_t pid = -1;
  const int status = ::posix_spawn(&pid, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(sv[1]);
  if (status != 0) {
    ::close(sv[0]);
    throw std::runtime_error("MP4: cannot start " + ffmpeg.string() + ": " + std::strerror(status));
  }
  fd_ = sv[0];
  pid_ = pid;
}

Mp4Writer::~Mp4Writer() {
  try {
    close();
  } catch (...) {  // NOLINT: a destructor must not throw; close() explicitly to see errors
  }
}

bool Mp4Writer::write(const FrameView& frame) {
  if (fd_ < 0) {
    error_ = "writer is closed";
    return false;
  }
  if (frame.width != options_.width || frame.height != options_.height || frame.empty()) {
    error_ = "frame size differs from the writer's " + std::to_string(options_.width) + "x" +
             std::to_string(options_.height);
    return false;
  }
  const std::size_t row = static_cast<std::size_t>(frame.width) * 4U;
  const bool contiguous = static_cast<std::size_t>(frame.stride) == row;
  const int rows = contiguous ? 1 : frame.height;
  const std::size_t chunk = contiguous ? row * static_cast<std::size_t>(frame.height) : row;
  for (int y = 0; y < rows; ++y) {
    const auto* data = frame.bgrx + static_cast<std::ptrdiff_t>(y) * frame.stride;
    std::size_t sent = 0;
    while (sent < chunk) {
      const ssize_t n = ::send(fd_, data + sent, chunk - sent, MSG_NOSIGNAL);
      if (n < 0) {
        if (errno == EINTR) continue;
        error_ = std::string("ffmpeg stopped reading: ") + std::strerror(errno);
        return false;
      }
      sent += static_cast<std::size_t>(n);
    }
  }
  ++frames_;
  return true;
}

void Mp4Writer::close() {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
  if (pid_ < 0) return;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("MP4: ffmpeg failed writing " + path_.string() + " (exit status " +
                             std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                             (error_.empty() ? std::string() : "; " + error_) + ")");
  }
}

}  // namespace bodyfollow::gui
