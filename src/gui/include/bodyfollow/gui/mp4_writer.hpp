#pragma once
// An MP4 of the operator view: frames piped as raw video to an ffmpeg subprocess.
//
// Frames go to ffmpeg's stdin as rawvideo bgr0 (the frame's own layout, no conversion);
// ffmpeg encodes with libx264 (Debian's ffmpeg has it; mpeg4 is the fallback choice).
#include <filesystem>
#include <string>

#include "bodyfollow/gui/frame.hpp"

namespace bodyfollow::gui {

struct Mp4Options {
  int width = 1280;
  int height = 720;
  double frames_per_second = 30.0;
  std::string codec = "libx264";  // or "mpeg4"
  int crf = 23;                   // libx264 quality (lower: better, larger)
  std::string ffmpeg = "ffmpeg";  // program name (searched on PATH) or path
};

class Mp4Writer {
 public:
  // Starts ffmpeg writing to `path`. Throws std::runtime_error when ffmpeg is not found
  // ("install ffmpeg ...") or cannot be started.
  Mp4Writer(const std::filesystem::path& path, const Mp4Options& options);
  ~Mp4Writer();  // finishes the file if close() was not called (errors are then dropped)
  Mp4Writer(const Mp4Writer&) = delete;
  Mp4Writer& operator=(const Mp4Writer&) = delete;

  // Appends a frame of the configured size. Returns false if ffmpeg has gone away or the
  // size differs (error() says which); the file is then incomplete.
  bool write(const FrameView& frame);
  // Ends the stream and waits for ffmpeg; throws std::runtime_error if it failed.
  void close();

  [[nodiscard]] long frames_written() const { return frames_; }
  [[nodiscard]] const std::string& error() const { return error_; }

 private:
  Mp4Options options_;
  std::filesystem::path path_;
  int fd_ = -1;
  int pid_ = -1;
  long frames_ = 0;
  std::string error_;
};

// The ffmpeg program found on PATH (or the path given, if executable); empty when missing.
[[nodiscard]] std::filesystem::path find_program(const std::string& name);

}  // namespace bodyfollow::gui
