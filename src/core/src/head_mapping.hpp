#pragma once
// Headset orientation -> head pan/tilt targets (Algorithm 1, line 5).
#include "bodyfollow/core/commands.hpp"
#include "bodyfollow/core/explanation.hpp"
#include "bodyfollow/core/head_config.hpp"
#include "bodyfollow/core/operator_input.hpp"

namespace bodyfollow::core {

// pan = headset yaw, tilt = headset elevation - pitch_offset, each clamped to its range
// (reported), then the optional low-pass filter from `previous`. An untracked headset holds
// `previous`.
[[nodiscard]] HeadCommand map_head(const HeadConfig& config, const Headset& headset, double dt,
                                   const HeadCommand& previous, HeadExplanation& why) noexcept;

// A measured or held head position, clamped into the mapping's range (start-up).
[[nodiscard]] HeadCommand clamp_head(const HeadConfig& config, double pan, double tilt) noexcept;

}  // namespace bodyfollow::core
