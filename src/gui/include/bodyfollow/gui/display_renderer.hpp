#pragma once
// Draws a DisplaySnapshot over its camera image into a frame (Cairo, software).
//
// Construction allocates the frame and a camera staging buffer; render() then reuses them.
// Not thread-safe: one renderer per render thread.
#include <filesystem>
#include <memory>

#include "bodyfollow/gui/display_layout.hpp"
#include "bodyfollow/gui/display_snapshot.hpp"
#include "bodyfollow/gui/frame.hpp"
#include "bodyfollow/gui/view_geometry.hpp"

namespace bodyfollow::gui {

class DisplayRenderer {
 public:
  // Throws std::invalid_argument listing the layout's problems (config::validate).
  explicit DisplayRenderer(const DisplayLayout& layout = {});
  ~DisplayRenderer();
  DisplayRenderer(const DisplayRenderer&) = delete;
  DisplayRenderer& operator=(const DisplayRenderer&) = delete;

  // Composes the frame; the view stays valid until the next render() or destruction.
  FrameView render(const DisplaySnapshot& snapshot);
  [[nodiscard]] FrameView frame() const;

  // Writes the last rendered frame as PNG; throws std::runtime_error naming the file.
  void write_png(const std::filesystem::path& path) const;

  [[nodiscard]] const DisplayLayout& layout() const;
  [[nodiscard]] const ViewGeometry& geometry() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bodyfollow::gui
