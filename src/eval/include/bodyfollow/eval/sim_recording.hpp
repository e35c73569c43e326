#pragma once
// Recording a simulated session: the trial metadata of a study scene, and one TickRecord per
// session tick with the scene block (base, hands, objects, task events) from the simulator.
// The same records come from a real robot with a tracker in place of the task monitor.
#include <cstdint>
#include <string>

#include "bodyfollow/config/app_config.hpp"
#include "bodyfollow/eval/session_meta.hpp"
#include "bodyfollow/eval/tick_record.hpp"
#include "bodyfollow/session/session.hpp"
#include "bodyfollow/sim/scene_description.hpp"
#include "bodyfollow/sim/task_monitor.hpp"

namespace bodyfollow::eval {

// Metadata of a simulated trial: the configuration (YAML and hash) the session runs with, its
// scene's objects and target regions, who and what.
[[nodiscard]] SessionMeta sim_session_meta(const sim::SceneDescription& scene,
                                           const config::AppConfig& config,
                                           const std::string& participant,
                                           const std::string& interface, std::uint64_t seed);

// The tick as a record; `monitor` must have been updated after this tick's physics.
// Allocation-free.
void fill_tick_record(const session::SessionTick& tick, const sim::TaskMonitor& monitor,
                      TickRecord& out) noexcept;

}  // namespace bodyfollow::eval
