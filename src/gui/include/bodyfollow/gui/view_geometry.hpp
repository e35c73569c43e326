#pragma once
// Where each part of the display sits in the frame, and how the two mini-model views map
// base_footprint coordinates to pixels. Shared by the renderer and by tests that look up
// the pixel of a marker.
#include "bodyfollow/gui/display_layout.hpp"
#include "bodyfollow/gui/display_snapshot.hpp"

namespace bodyfollow::gui {

struct PixelRect {
  double x = 0.0;  // left, px
  double y = 0.0;  // top, px
  double w = 0.0;
  double h = 0.0;
};
struct Pixel {
  double x = 0.0;
  double y = 0.0;
};

struct ViewGeometry {
  PixelRect arm_panel;        // top left: arm control states and grippers
  PixelRect timer_panel;      // top centre: task timer
  PixelRect back_view;        // right, upper: the robot seen from behind (y, z)
  PixelRect top_view;         // right, lower: the robot seen from above (x, y)
  PixelRect indicator_panel;  // bottom left: coupled-control indicator
  double font_size = 16.0;    // px
  double back_scale = 1.0;    // px per m
  double top_scale = 1.0;     // px per m
  Pixel back_origin;          // pixel of y = 0, z = 0 in the back view
  Pixel top_origin;           // pixel of the robot (x = 0, y = 0) in the top view

  [[nodiscard]] static ViewGeometry from(const DisplayLayout& layout);

  // Back view: seen from behind, the robot's left (+y) is on the left of the screen.
  [[nodiscard]] Pixel back(double y, double z) const {
    return {back_origin.x - y * back_scale, back_origin.y - z * back_scale};
  }
  // Top view: forward (+x) is up, left (+y) is left.
  [[nodiscard]] Pixel top(double x, double y) const {
    return {top_origin.x - y * top_scale, top_origin.y - x * top_scale};
  }
};

}  // namespace bodyfollow::gui
