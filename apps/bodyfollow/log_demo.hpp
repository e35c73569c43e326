#pragma once
// `bodyfollow log demo`: a small scripted session recorded through the real controller and
// session writer, so replay, CSV export and metrics can be tried (and documented) without a
// simulator or a participant.
#include <filesystem>

#include "bodyfollow/config/app_config.hpp"

namespace bodyfollow::app {

struct DemoSummary {
  std::size_t ticks = 0;
  std::size_t dropped = 0;
};

// Writes the session to `path` (which must not exist). The configuration's controller
// section, with every channel in mode `both`, drives the controller; its YAML goes into the
// header.
DemoSummary record_demo_session(const std::filesystem::path& path, const config::AppConfig& app,
                                const std::filesystem::path& urdf);

}  // namespace bodyfollow::app
