#pragma once
// Defined display states: the documentation images, the golden-image tests and the
// benchmark all draw these.
#include <array>
#include <optional>
#include <string_view>

#include "bodyfollow/gui/arm_markers.hpp"
#include "bodyfollow/gui/display_snapshot.hpp"

namespace bodyfollow::gui {

enum class ExampleState : std::uint8_t {
  baseline_touchpad = 0,   // baseline mode: touchpad arrows for base translation and torso
  coupled_boundary = 1,    // coupled mode: a hand past x_max, base driven forward, and why
  slow_near_table = 2,     // slow mode beside a table: yellow height line, red sectors
  elbow_alert = 3,         // an elbow near a shelf: red elbow, arm paused
  end_effector_block = 4,  // a hand under a table edge: red wrist and torso links
};
inline constexpr std::array<std::string_view, 5> kExampleStateNames{
    "baseline_touchpad", "coupled_boundary", "slow_near_table", "elbow_alert",
    "end_effector_block"};

[[nodiscard]] std::optional<ExampleState> find_example_state(std::string_view name);

// The snapshot of an example state; markers from FK on `kinematics`. The camera image is a
// synthetic 640x480 room (deterministic), so examples need no simulator.
[[nodiscard]] DisplaySnapshot example_snapshot(ExampleState state,
                                               const ArmMarkerKinematics& kinematics);

// A synthetic RGB8 camera image of a room with a table (deterministic).
[[nodiscard]] CameraImage synthetic_camera_image(int width, int height);

}  // namespace bodyfollow::gui
