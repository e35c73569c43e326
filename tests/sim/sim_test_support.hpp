#pragma once
// Paths to the shipped robot and scenes, for the sim tests.
#include <filesystem>

namespace bodyfollow::testing {

inline std::filesystem::path source_dir() {
  return BODYFOLLOW_SOURCE_DIR;
}

}  // namespace bodyfollow::testing
