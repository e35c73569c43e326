#pragma once
// A rendered display frame: 4 bytes per pixel in memory order B, G, R, unused (Cairo's
// native RGB24 on little-endian machines; libturbojpeg's TJPF_BGRX, ffmpeg's bgr0).
#include <cstddef>
#include <cstdint>

namespace bodyfollow::gui {

struct FrameView {
  const std::uint8_t* bgrx = nullptr;
  int width = 0;
  int height = 0;
  int stride = 0;  // bytes per row (>= 4 * width)

  [[nodiscard]] bool empty() const { return bgrx == nullptr || width <= 0 || height <= 0; }
  // Red, green, blue of pixel (x, y).
  [[nodiscard]] std::uint8_t red(int x, int y) const { return at(x, y)[2]; }
  [[nodiscard]] std::uint8_t green(int x, int y) const { return at(x, y)[1]; }
  [[nodiscard]] std::uint8_t blue(int x, int y) const { return at(x, y)[0]; }

 private:
  [[nodiscard]] const std::uint8_t* at(int x, int y) const {
    return bgrx + static_cast<std::ptrdiff_t>(y) * stride + static_cast<std::ptrdiff_t>(x) * 4;
  }
};

}  // namespace bodyfollow::gui
