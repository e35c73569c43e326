#pragma once
// Where the program finds its shipped data (models/, config/).
#include <filesystem>

namespace bodyfollow::app {

// The folder holding models/ and config/: $BODYFOLLOW_DATA_DIR if set, else the source tree
// the program was built from.
[[nodiscard]] std::filesystem::path data_dir();
[[nodiscard]] std::filesystem::path default_urdf();    // models/tiago_dual_omni/...urdf
[[nodiscard]] std::filesystem::path default_config();  // config/default.yaml

}  // namespace bodyfollow::app
