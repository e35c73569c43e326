#pragma once
// The data folder of the trial tools (trial_trace, trial_completion): $BODYFOLLOW_DATA_DIR if
// set, as for the bodyfollow app, else the source tree. A copy of models/ with an edited scene
// (docs/participants.md: the cloth alone) runs the same trials on it.
#include <cstdlib>
#include <filesystem>

namespace bodyfollow::eval {

inline std::filesystem::path tool_data_dir() {
  if (const char* env = std::getenv("BODYFOLLOW_DATA_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  return BODYFOLLOW_SOURCE_DIR;
}

}  // namespace bodyfollow::eval
