#pragma once
// The torso command from its channel mode: right-touchpad steps (baseline) and/or the eq. 6
// sum (coupled), then the torso range and the perception blocks.
#include "bodyfollow/core/channel_modes.hpp"
#include "bodyfollow/core/commands.hpp"
#include "bodyfollow/core/explanation.hpp"
#include "bodyfollow/core/perception.hpp"
#include "bodyfollow/core/press_events.hpp"
#include "bodyfollow/core/torso_config.hpp"

namespace bodyfollow::core {

struct TorsoChannelInput {
  ChannelMode mode = ChannelMode::coupled;
  PadDirection pad = PadDirection::none;  // right pad, classified (up/down drive the torso)
  bool pad_edge = false;                  // the pad's direction changed to `pad` this tick
  double pad_y = 0.0;                     // for the explanation
  const TorsoTerms* terms = nullptr;      // eq. 2 / eq. 4 terms (evaluated unless baseline)
  double dt = 0.0;
  const MotionBlocks* blocked = nullptr;
};

// Updates `target` (the held torso position) and returns the command; fills `why`.
[[nodiscard]] TorsoCommand torso_channel(const TorsoConfig& config, const TorsoChannelInput& in,
                                         double& target, CommandExplanation& why,
                                         double& step_applied) noexcept;

}  // namespace bodyfollow::core
