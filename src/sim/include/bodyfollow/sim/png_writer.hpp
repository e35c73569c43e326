#pragma once
// Writes an 8-bit RGB image as PNG (zlib deflate; no other dependency).
#include <filesystem>

#include "bodyfollow/core/robot_port.hpp"

namespace bodyfollow::sim {

// Throws std::runtime_error naming the file if it cannot be written.
void write_png(const std::filesystem::path& path, const core::RgbImage& image);

}  // namespace bodyfollow::sim
