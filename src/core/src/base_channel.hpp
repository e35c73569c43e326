#pragma once
// The base twist from its three channel modes: touchpads (baseline) and/or eqs. 3, 5, 7
// (coupled), then the perception blocks.
#include "bodyfollow/core/base_config.hpp"
#include "bodyfollow/core/channel_modes.hpp"
#include "bodyfollow/core/commands.hpp"
#include "bodyfollow/core/explanation.hpp"
#include "bodyfollow/core/perception.hpp"
#include "bodyfollow/core/press_events.hpp"

namespace bodyfollow::core {

struct BaseChannelInput {
  ChannelModes modes;
  PadDirection translation_pad = PadDirection::none;  // left pad (8 directions)
  PadDirection rotation_pad = PadDirection::none;     // right pad (left/right rotate)
  double left_pad_x = 0.0;                            // for the explanation
  double left_pad_y = 0.0;
  double right_pad_x = 0.0;
  const Term* rotation_term = nullptr;     // eq. 3 (evaluated unless the channel is baseline)
  const ReachCandidates* reach = nullptr;  // eq. 5 candidates of the active arms
  const Perception* perception = nullptr;
};

struct BaseExplanations {
  CommandExplanation vx;
  CommandExplanation vy;
  CommandExplanation wz;
  std::uint8_t candidates = 0;  // eq. 5 candidates that entered eq. 7's choice
};

[[nodiscard]] BaseTwist base_channel(const BaseConfig& config, const BaseChannelInput& in,
                                     BaseExplanations& why) noexcept;

}  // namespace bodyfollow::core
