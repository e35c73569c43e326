#include "bodyfollow/gui/png_writer.hpp"

#include <cairo.h>

#include <stdexcept>
#include <string>

namespace bodyfollow::gui {

void write_png(const FrameView& frame, const std::filesystem::path& path) {
  if (frame.empty()) throw std::runtime_error("PNG: empty frame for " + path.string());
  // Cairo only reads the pixels here; the const_cast is for its C signature.
  cairo_surface_t* surface = cairo_image_surface_create_for_data(
      const_cast<unsigned char*>(frame.bgrx), CAIRO_FORMAT_RGB24, frame.width, frame.height,
      frame.stride);
  const cairo_status_t status = cairo_surface_write_to_png(surface, path.c_str());
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error("PNG: cannot write " + path.string() + ": " +
                             cairo_status_to_string(status));
  }
}

}  // namespace bodyfollow::gui
