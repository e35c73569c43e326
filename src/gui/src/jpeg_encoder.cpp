#include "bodyfollow/gui/jpeg_encoder.hpp"

#include <turbojpeg.h>

#include <stdexcept>

namespace bodyfollow::gui {

JpegEncoder::JpegEncoder(int width, int height, int quality)
    : handle_(tjInitCompress()), width_(width), height_(height), quality_(quality) {
  if (handle_ == nullptr) throw std::runtime_error("JPEG: tjInitCompress failed");
  capacity_ = tjBufSize(width, height, TJSAMP_420);
  buffer_ = tjAlloc(static_cast<int>(capacity_));
  if (buffer_ == nullptr) {
    tjDestroy(handle_);
    throw std::runtime_error("JPEG: cannot allocate the output buffer");
  }
}

JpegEncoder::~JpegEncoder() {
  tjFree(buffer_);
  tjDestroy(handle_);
}

std::span<const std::uint8_t> JpegEncoder::encode(const FrameView& frame) {
  if (frame.width != width_ || frame.height != height_ || frame.empty()) {
    error_ = "frame size differs from the encoder's";
    return {};
  }
  unsigned long size = capacity_;
  // TJFLAG_NOREALLOC: write into our buffer (sized by tjBufSize for the worst case) only.
  const int status =
      tjCompress2(handle_, frame.bgrx, frame.width, frame.stride, frame.height, TJPF_BGRX, &buffer_,
                  &size, TJSAMP_420, quality_, TJFLAG_NOREALLOC | TJFLAG_FASTDCT);
  if (status != 0) {
    error_ = tjGetErrorStr2(handle_);
    return {};
  }
  error_ = "";
  return {buffer_, static_cast<std::size_t>(size)};
}

}  // namespace bodyfollow::gui
