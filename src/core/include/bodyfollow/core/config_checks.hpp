#pragma once
// Cross-field rules shared by the controller's configuration sections (set-up time only).
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "bodyfollow/core/config_schema.hpp"

namespace bodyfollow::core {

[[nodiscard]] inline std::string key_path(const std::string& section, std::string_view key) {
  return section.empty() ? std::string(key) : section + "." + std::string(key);
}

// Reports "<lower_key> (a) must be below <upper_key> (b)" at lower_key unless a < b.
inline void require_below(const std::string& section, std::string_view lower_key, double lower,
                          std::string_view upper_key, double upper,
                          std::vector<config::Problem>& out) {
  if (lower < upper) return;
  std::ostringstream m;
  m << lower_key << " (" << lower << ") must be below " << upper_key << " (" << upper << ")";
  out.push_back({key_path(section, lower_key), m.str()});
}

}  // namespace bodyfollow::core
