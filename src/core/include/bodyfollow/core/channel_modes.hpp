#pragma once
// Which interface drives each supporting body channel (paper, Phase II: participants could
// switch between the baseline and coupled egocentric control for torso and base at any time).
#include <array>
#include <cstdint>
#include <string_view>

namespace bodyfollow::core {

enum class ChannelMode : std::uint8_t {
  baseline = 0,  // touchpad only (Algorithm 1); the coupling rules are off on this channel
  coupled = 1,   // coupling rules only (eqs. 2-7); the touchpad is ignored on this channel
  both = 2,      // coupling rules, overridden by the touchpad while it is pressed
};
inline constexpr std::array<std::string_view, 3> kChannelModeNames{"baseline", "coupled", "both"};

struct ChannelModes {
  ChannelMode torso = ChannelMode::coupled;
  ChannelMode base_rotation = ChannelMode::coupled;
  ChannelMode base_forward_backward = ChannelMode::coupled;
  ChannelMode base_sideways = ChannelMode::coupled;

  friend bool operator==(const ChannelModes&, const ChannelModes&) = default;

  template <class V>
  void describe(V& v) {
    v.choice("torso", torso, kChannelModeNames,
             "Torso height: right touchpad up/down (baseline), head tilt and end-effector height "
             "(coupled, eqs. 2, 4, 6), or coupled with the touchpad overriding while pressed "
             "(both). Default coupled: Table I, coupled egocentric column.");
    v.choice("base_rotation", base_rotation, kChannelModeNames,
             "Base rotation: right touchpad left/right (baseline) or head pan (coupled, eq. 3).");
    v.choice("base_forward_backward", base_forward_backward, kChannelModeNames,
             "Base vx: left touchpad (baseline) or end-effector x against the workspace region "
             "(coupled, eqs. 5, 7).");
    v.choice("base_sideways", base_sideways, kChannelModeNames,
             "Base vy: left touchpad (baseline) or end-effector y against the workspace region "
             "(coupled, eqs. 5, 7).");
  }
};

// Every channel in the same mode (the paper's two interfaces, and `both`).
[[nodiscard]] constexpr ChannelModes all_channels(ChannelMode mode) {
  return {mode, mode, mode, mode};
}

}  // namespace bodyfollow::core
