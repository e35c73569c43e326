#pragma once
// The active control mapping as a table like the paper's Table I, with the thresholds and
// speeds in force (for `bodyfollow explain`, the docs and the GUI). Set-up time only.
#include <string>
#include <vector>

#include "bodyfollow/core/controller_config.hpp"

namespace bodyfollow::core {

struct MappingRow {
  std::string component;              // Table I's first column
  std::string mode;                   // the channel's mode, or "direct" (head, arms)
  std::vector<std::string> baseline;  // the baseline column, one rule per line
  std::vector<std::string> coupled;   // the coupled egocentric column, one rule per line
};

struct MappingTable {
  std::vector<MappingRow> rows;    // head, arms, torso, base rotation, base fwd/back, sideways
  std::vector<std::string> notes;  // press detection, frames, hysteresis, mode semantics
};

[[nodiscard]] MappingTable mapping_table(const ControllerConfig& config, const ChannelModes& modes);
[[nodiscard]] inline MappingTable mapping_table(const ControllerConfig& config) {
  return mapping_table(config, config.modes);
}

}  // namespace bodyfollow::core
