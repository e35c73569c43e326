#pragma once
// Stable names of the controller's enums, for logs, the GUI and `bodyfollow explain`.
#include <string_view>

#include "bodyfollow/core/channel_modes.hpp"
#include "bodyfollow/core/commands.hpp"
#include "bodyfollow/core/explanation.hpp"
#include "bodyfollow/core/perception.hpp"
#include "bodyfollow/core/press_events.hpp"
#include "bodyfollow/core/step_status.hpp"

namespace bodyfollow::core {

[[nodiscard]] std::string_view to_string(Side side) noexcept;
[[nodiscard]] std::string_view to_string(Rule rule) noexcept;
[[nodiscard]] std::string_view to_string(Boundary boundary) noexcept;
[[nodiscard]] std::string_view to_string(ArmMode mode) noexcept;
[[nodiscard]] std::string_view to_string(ArmTransition transition) noexcept;
[[nodiscard]] std::string_view to_string(GripperCommand command) noexcept;
[[nodiscard]] std::string_view to_string(ChannelMode mode) noexcept;
[[nodiscard]] std::string_view to_string(BaseSpeedMode mode) noexcept;
[[nodiscard]] std::string_view to_string(Button button) noexcept;
[[nodiscard]] std::string_view to_string(PadDirection direction) noexcept;
[[nodiscard]] std::string_view to_string(StepStatus status) noexcept;
[[nodiscard]] std::string_view to_string(InputField field) noexcept;

}  // namespace bodyfollow::core
