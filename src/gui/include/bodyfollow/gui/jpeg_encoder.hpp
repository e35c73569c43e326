#pragma once
// JPEG frames for streaming to a headset (libturbojpeg, tjCompress2 into a buffer allocated
// once for the worst case of the frame size).
#include <cstddef>
#include <cstdint>
#include <span>

#include "bodyfollow/gui/frame.hpp"

namespace bodyfollow::gui {

class JpegEncoder {
 public:
  // quality 1..100; chroma subsampled 4:2:0. Throws std::runtime_error when libturbojpeg
  // cannot be initialised.
  JpegEncoder(int width, int height, int quality = 85);
  ~JpegEncoder();
  JpegEncoder(const JpegEncoder&) = delete;
  JpegEncoder& operator=(const JpegEncoder&) = delete;

  // Encodes frame (of the constructor's size); the bytes stay valid until the next call.
  // Returns an empty span (and error() says why) on failure or a size mismatch.
  [[nodiscard]] std::span<const std::uint8_t> encode(const FrameView& frame);
  [[nodiscard]] const char* error() const { return error_; }

 private:
  void* handle_ = nullptr;
  int width_, height_, quality_;
  unsigned char* buffer_ = nullptr;
  unsigned long capacity_ = 0;
  const char* error_ = "";
};

}  // namespace bodyfollow::gui
