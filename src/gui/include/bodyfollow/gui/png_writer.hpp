#pragma once
// PNG snapshots of a frame (Cairo's PNG writer).
#include <filesystem>

#include "bodyfollow/gui/frame.hpp"

namespace bodyfollow::gui {

// Throws std::runtime_error naming the file when it cannot be written.
void write_png(const FrameView& frame, const std::filesystem::path& path);

}  // namespace bodyfollow::gui
