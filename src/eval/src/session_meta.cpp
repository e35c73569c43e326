#include "bodyfollow/eval/session_meta.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "bodyfollow/core/names.hpp"
#include "bodyfollow_software_version.hpp"  // generated on every build (src/eval/CMakeLists.txt)

namespace bodyfollow::eval {
namespace {

using nlohmann::json;

json vec3_json(const core::Vec3& v) {
  return json::array({v.x, v.y, v.z});
}

core::ChannelMode mode_from(const json& j, const char* key, std::string_view source) {
  const std::string name = j.at(key).get<std::string>();
  for (std::size_t i = 0; i < core::kChannelModeNames.size(); ++i) {
    if (core::kChannelModeNames[i] == name) return static_cast<core::ChannelMode>(i);
  }
  throw std::runtime_error(std::string(source) + ": metadata modes." + key + ": unknown mode '" +
                           name + "' (baseline, coupled, both)");
}

core::Vec3 vec3_from(const json& j) {
  if (!j.is_array() || j.size() != 3) throw std::runtime_error("expected [x, y, z]");
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

}  // namespace

std::string config_hash(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : text) {
    h ^= static_cast<std::uint8_t>(c);
    h *= 0x100000001b3ULL;
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

std::string_view software_version() {
  return BODYFOLLOW_SOFTWARE_VERSION;
}

std::string to_json(const SessionMeta& meta) {
  json objects = json::array();
  for (const SceneObject& o : meta.objects) {
    objects.push_back({{"name", o.name},
                       {"target_centre", vec3_json(o.target_centre)},
                       {"target_size", vec3_json(o.target_size)}});
  }
  const json j{{"participant", meta.participant},
               {"task", meta.task},
               {"interface", meta.interface},
               {"modes",
                {{"torso", core::to_string(meta.modes.torso)},
                 {"base_rotation", core::to_string(meta.modes.base_rotation)},
                 {"base_forward_backward", core::to_string(meta.modes.base_forward_backward)},
                 {"base_sideways", core::to_string(meta.modes.base_sideways)}}},
               {"seed", meta.seed},
               {"config_yaml", meta.config_yaml},
               {"config_hash", meta.config_hash},
               {"software_version", meta.software_version},
               {"urdf", meta.urdf},
               {"objects", objects}};
  return j.dump();
}

SessionMeta meta_from_json(std::string_view text, std::string_view source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw std::runtime_error(std::string(source) + ": header metadata is not JSON: " + e.what());
  }
  SessionMeta m;
  const char* key = "";
  try {
    key = "participant";
    m.participant = j.at(key).get<std::string>();
    key = "task";
    m.task = j.at(key).get<std::string>();
    key = "interface";
    m.interface = j.at(key).get<std::string>();
    key = "modes";
    const json& modes = j.at(key);
    m.modes = {mode_from(modes, "torso", source), mode_from(modes, "base_rotation", source),
               mode_from(modes, "base_forward_backward", source),
               mode_from(modes, "base_sideways", source)};
    key = "seed";
    m.seed = j.at(key).get<std::uint64_t>();
    key = "config_yaml";
    m.config_yaml = j.at(key).get<std::string>();
    key = "config_hash";
    m.config_hash = j.at(key).get<std::string>();
    key = "software_version";
    m.software_version = j.at(key).get<std::string>();
    key = "urdf";
    m.urdf = j.at(key).get<std::string>();
    key = "objects";
    for (const json& o : j.at(key)) {
      m.objects.push_back({o.at("name").get<std::string>(), vec3_from(o.at("target_centre")),
                           vec3_from(o.at("target_size"))});
    }
  } catch (const json::exception& e) {
    throw std::runtime_error(std::string(source) + ": header metadata key '" + key +
                             "': " + e.what());
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    if (what.rfind(std::string(source), 0) == 0) throw;
    throw std::runtime_error(std::string(source) + ": header metadata key '" + key + "': " + what);
  }
  return m;
}

}  // namespace bodyfollow::eval
