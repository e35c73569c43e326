#include "data_paths.hpp"

#include <cstdlib>

namespace bodyfollow::app {

std::filesystem::path data_dir() {
  if (const char* env = std::getenv("BODYFOLLOW_DATA_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  return BODYFOLLOW_SOURCE_DIR;
}

std::filesystem::path default_urdf() {
  return data_dir() / "models" / "tiago_dual_omni" / "tiago_dual_omni.urdf";
}

std::filesystem::path default_config() { return data_dir() / "config" / "default.yaml"; }

}  // namespace bodyfollow::app
