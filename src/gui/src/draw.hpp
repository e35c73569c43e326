#pragma once
// The parts of the display, each drawn by its own function (internal to the gui module).
#include <cairo.h>

#include <array>
#include <cstdint>

#include "bodyfollow/gui/display_layout.hpp"
#include "bodyfollow/gui/display_snapshot.hpp"
#include "bodyfollow/gui/view_geometry.hpp"

namespace bodyfollow::gui {

struct Canvas {
  cairo_t* cr = nullptr;
  const DisplayLayout& layout;
  const ViewGeometry& g;
};

// Marker sizes, in px, scaled with the frame height.
struct MarkerSizes {
  double shoulder = 3.0;
  double joint = 7.0;  // elbows and wrists ("large circles")
  double link = 2.0;
};
[[nodiscard]] MarkerSizes marker_sizes(const ViewGeometry& g);

// Both arms' links and markers in one view; `project` maps a Point3 to its pixel there.
// Shoulders small blue dots, elbows large blue circles (red: near an obstacle), wrists large
// orange circles (red: that arm's end-effector rule blocks motion).
template <class Project>
void draw_arm_markers(const Canvas& c, const DisplaySnapshot& s, Project project);

// One side of the coupled-control region as drawn in a view, and the bound it shows.
struct RegionEdge {
  Pixel a, b;
  std::uint8_t bit = 0;    // BoundaryBit
  const char* label = "";  // e.g. "x_max", drawn beside the edge when it is active
};
// Light-blue dotted lines; an active boundary (an end effector past it) solid-dotted,
// thicker and labelled.
void draw_region_edges(const Canvas& c, const CouplingRegion& region,
                       const std::array<RegionEdge, 4>& edges);

void draw_back_view(const Canvas& c, const DisplaySnapshot& s);
void draw_top_view(const Canvas& c, const DisplaySnapshot& s);
void draw_arm_panel(const Canvas& c, const DisplaySnapshot& s);
void draw_timer(const Canvas& c, const DisplaySnapshot& s);
void draw_indicator(const Canvas& c, const DisplaySnapshot& s);

}  // namespace bodyfollow::gui

#include "draw_arm_markers.hpp"
