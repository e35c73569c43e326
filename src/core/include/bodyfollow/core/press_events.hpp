#pragma once
// Button and touchpad presses, one event per press edge, for the study's control-effort
// metrics ("number of controller button presses", paper Sec. IV).
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "bodyfollow/core/geometry.hpp"

namespace bodyfollow::core {

enum class Button : std::uint8_t { grip = 0, menu = 1, trigger = 2, touchpad = 3 };

// Touchpad direction in the pad's own frame (up = away from the hand). Buttons use none.
enum class PadDirection : std::uint8_t {
  none = 0,
  up,
  down,
  left,
  right,
  up_left,
  up_right,
  down_left,
  down_right,
};

struct PressEvent {
  Side side = Side::left;
  Button button = Button::grip;
  PadDirection direction = PadDirection::none;
  friend bool operator==(const PressEvent&, const PressEvent&) = default;
};

// At most one edge per button per hand per tick: 2 hands x 4 buttons.
inline constexpr std::size_t kMaxPressEvents = 8;

struct PressEvents {
  std::array<PressEvent, kMaxPressEvents> items{};
  std::uint8_t count = 0;

  [[nodiscard]] std::span<const PressEvent> view() const { return {items.data(), count}; }
  void push(const PressEvent& e) {
    if (count < kMaxPressEvents) items[count++] = e;
  }
  friend bool operator==(const PressEvents&, const PressEvents&) = default;
};

}  // namespace bodyfollow::core
