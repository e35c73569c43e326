#include "bodyfollow/gui/display_renderer.hpp"

#include <cairo.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "bodyfollow/gui/png_writer.hpp"
#include "draw.hpp"

namespace bodyfollow::gui {
namespace {

// RGB8 rows into Cairo's xRGB32 rows (B, G, R, x in memory on little-endian machines).
void rgb_to_xrgb(const std::uint8_t* rgb, int width, int height, std::uint8_t* out,
                 int out_stride) {
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* src = rgb + static_cast<std::ptrdiff_t>(y) * width * 3;
    auto* dst = reinterpret_cast<std::uint32_t*>(out + static_cast<std::ptrdiff_t>(y) * out_stride);
    for (int x = 0; x < width; ++x) {
      dst[x] = (std::uint32_t{src[0]} << 16U) | (std::uint32_t{src[1]} << 8U) | src[2];
      src += 3;
    }
  }
}

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using Context = std::unique_ptr<cairo_t, ContextDeleter>;

Surface make_surface(int width, int height) {
  Surface s(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
  if (cairo_surface_status(s.get()) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(
        "display: cannot create a " + std::to_string(width) + "x" + std::to_string(height) +
        " Cairo surface: " + cairo_status_to_string(cairo_surface_status(s.get())));
  }
  return s;
}

DisplayLayout validated(const DisplayLayout& layout) {
  const auto problems = config::validate(layout, "display");
  if (!problems.empty()) {
    std::string message = "invalid display layout:";
    for (const auto& p : problems) message += "\n  " + p.path + ": " + p.message;
    throw std::invalid_argument(message);
  }
  return layout;
}

}  // namespace

struct DisplayRenderer::Impl {
  DisplayLayout layout;
  ViewGeometry geometry;
  Surface frame;
  Context cr;
  // Source byte offsets of each frame row and column for the current camera size.
  std::vector<std::size_t> row_offset, column_offset;
  int table_width = 0, table_height = 0;
  bool rendered = false;

  void build_tables(const CameraImage& image) {
    const double scale = std::max(static_cast<double>(layout.width) / image.width,
                                  static_cast<double>(layout.height) / image.height);
    const double x0 = 0.5 * (image.width - layout.width / scale);
    const double y0 = 0.5 * (image.height - layout.height / scale);
    row_offset.resize(static_cast<std::size_t>(layout.height));
    column_offset.resize(static_cast<std::size_t>(layout.width));
    for (int y = 0; y < layout.height; ++y) {
      const int sy = std::clamp(static_cast<int>(y0 + (y + 0.5) / scale), 0, image.height - 1);
      row_offset[static_cast<std::size_t>(y)] = static_cast<std::size_t>(sy) * image.width * 3U;
    }
    for (int x = 0; x < layout.width; ++x) {
      const int sx = std::clamp(static_cast<int>(x0 + (x + 0.5) / scale), 0, image.width - 1);
      column_offset[static_cast<std::size_t>(x)] = static_cast<std::size_t>(sx) * 3U;
    }
    table_width = image.width;
    table_height = image.height;
  }

  explicit Impl(const DisplayLayout& l)
      : layout(validated(l)),
        geometry(ViewGeometry::from(layout)),
        frame(make_surface(layout.width, layout.height)),
        cr(cairo_create(frame.get())) {}

  void draw_camera(const CameraImage& image) {
    cairo_t* c = cr.get();
    if (image.empty()) {
      cairo_set_source_rgb(c, 0.24, 0.26, 0.28);  // neutral: no camera image yet
      cairo_paint(c);
      return;
    }
    if (image.width == layout.width && image.height == layout.height) {
      cairo_surface_flush(frame.get());
      rgb_to_xrgb(image.rgb.data(), image.width, image.height,
                  cairo_image_surface_get_data(frame.get()),
                  cairo_image_surface_get_stride(frame.get()));
      cairo_surface_mark_dirty(frame.get());
      return;
    }
    // Another size: scale to cover the frame, centred, by nearest neighbour through index
    // tables (re-built only when the camera size changes). Cairo's bilinear filter took
    // most of a frame's budget; at the usual 640x480 -> 1280x720 it is pixel doubling anyway.
    if (image.width != table_width || image.height != table_height) build_tables(image);
    cairo_surface_flush(frame.get());
    std::uint8_t* out = cairo_image_surface_get_data(frame.get());
    const int out_stride = cairo_image_surface_get_stride(frame.get());
    for (int y = 0; y < layout.height; ++y) {
      auto* dst =
          reinterpret_cast<std::uint32_t*>(out + static_cast<std::ptrdiff_t>(y) * out_stride);
      if (y > 0 &&
          row_offset[static_cast<std::size_t>(y)] == row_offset[static_cast<std::size_t>(y - 1)]) {
        // Upscaled: the same source row again, copy the row just converted.
        std::memcpy(dst, out + static_cast<std::ptrdiff_t>(y - 1) * out_stride,
                    static_cast<std::size_t>(layout.width) * 4U);
        continue;
      }
      const std::uint8_t* src_row = image.rgb.data() + row_offset[static_cast<std::size_t>(y)];
      for (int x = 0; x < layout.width; ++x) {
        const std::uint8_t* p = src_row + column_offset[static_cast<std::size_t>(x)];
        dst[x] = (std::uint32_t{p[0]} << 16U) | (std::uint32_t{p[1]} << 8U) | p[2];
      }
    }
    cairo_surface_mark_dirty(frame.get());
  }
};

DisplayRenderer::DisplayRenderer(const DisplayLayout& layout)
    : impl_(std::make_unique<Impl>(layout)) {}
DisplayRenderer::~DisplayRenderer() = default;

FrameView DisplayRenderer::render(const DisplaySnapshot& snapshot) {
  Impl& im = *impl_;
  im.draw_camera(snapshot.camera);
  const Canvas canvas{im.cr.get(), im.layout, im.geometry};
  cairo_set_line_cap(im.cr.get(), CAIRO_LINE_CAP_BUTT);
  draw_arm_panel(canvas, snapshot);
  draw_timer(canvas, snapshot);
  draw_indicator(canvas, snapshot);
  draw_back_view(canvas, snapshot);
  draw_top_view(canvas, snapshot);
  cairo_surface_flush(im.frame.get());
  im.rendered = true;
  return frame();
}

FrameView DisplayRenderer::frame() const {
  cairo_surface_t* s = impl_->frame.get();
  return {cairo_image_surface_get_data(s), cairo_image_surface_get_width(s),
          cairo_image_surface_get_height(s), cairo_image_surface_get_stride(s)};
}

void DisplayRenderer::write_png(const std::filesystem::path& path) const {
  gui::write_png(frame(), path);
}

const DisplayLayout& DisplayRenderer::layout() const {
  return impl_->layout;
}
const ViewGeometry& DisplayRenderer::geometry() const {
  return impl_->geometry;
}

}  // namespace bodyfollow::gui
