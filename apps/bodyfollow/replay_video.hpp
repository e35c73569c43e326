#pragma once
// `bodyfollow replay LOG --video F.mp4`: re-runs a simulated session's recorded commands on
// the simulator (same scene and seed) and renders the operator view of every frame, as the
// display showed it. The simulation is deterministic, so the re-simulated robot must pass
// through the recorded states; the result says how far it strayed.
#include <filesystem>

#include "bodyfollow/eval/session_log.hpp"

namespace bodyfollow::app {

struct ReplayVideoResult {
  long frames = 0;
  double max_joint_difference = 0.0;  // re-simulated vs recorded joint positions (rad or m)
  double max_base_difference = 0.0;   // m
};

// Throws std::runtime_error when the log's task is not a simulator scene or the video fails.
ReplayVideoResult render_replay_video(const eval::Session& session,
                                      const std::filesystem::path& mp4, double fps);

}  // namespace bodyfollow::app
