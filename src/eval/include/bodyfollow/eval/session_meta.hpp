#pragma once
// Trial metadata kept in the session log's header (UTF-8 JSON): who, which task and
// interface, the channel modes at the start, the seed, the configuration (its YAML text and
// hash, so a replay rebuilds the very controller), the software version, the robot model and
// the scene's objects with their target regions (for the manipulation-time measure).
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "bodyfollow/core/channel_modes.hpp"
#include "bodyfollow/core/geometry.hpp"

namespace bodyfollow::eval {

// An object of the task and the region it has to be placed in (axis-aligned box in W).
struct SceneObject {
  std::string name;
  core::Vec3 target_centre;  // m, in W
  core::Vec3 target_size;    // m, full edge lengths
};

struct SessionMeta {
  std::string participant;   // e.g. "P07" or "sim-03"
  std::string task;          // task / scene name
  std::string interface;     // "baseline", "coupled", or free text for mixed sessions
  core::ChannelModes modes;  // channel modes at the start (each tick records its own)
  std::uint64_t seed = 0;
  std::string config_yaml;  // the complete configuration the controller was built from
  std::string config_hash;  // config_hash(config_yaml)
  std::string software_version;
  std::string urdf;  // robot model the session ran with (data-folder relative or absolute)
  std::vector<SceneObject> objects;  // indexed as TaskEvent::object and p_W_O
};

// FNV-1a 64-bit of the text, as 16 lowercase hex digits (identifies a configuration; not a
// security hash).
[[nodiscard]] std::string config_hash(std::string_view text);
// The build's version: `git describe` at configure time when available, else the project
// version.
[[nodiscard]] std::string_view software_version();

[[nodiscard]] std::string to_json(const SessionMeta& meta);
// Throws std::runtime_error naming `source` and the key at fault.
[[nodiscard]] SessionMeta meta_from_json(std::string_view json, std::string_view source);

}  // namespace bodyfollow::eval
