#include "bodyfollow/gui/view_geometry.hpp"

#include <algorithm>

namespace bodyfollow::gui {

ViewGeometry ViewGeometry::from(const DisplayLayout& layout) {
  ViewGeometry g;
  const double W = layout.width;
  const double H = layout.height;
  const double m = layout.margin_fraction * H;
  const double side = layout.panel_fraction * H;
  g.font_size = H / 45.0 * layout.text_scale;

  g.back_view = {W - m - side, m, side, side};
  g.top_view = {W - m - side, 2.0 * m + side, side, side};
  const double left_width = std::max(0.0, W - side - 3.0 * m);
  g.arm_panel = {m, m, std::min(left_width * 0.5, 17.5 * g.font_size), 3.6 * g.font_size};
  g.timer_panel = {g.arm_panel.x + g.arm_panel.w + m, m, 9.5 * g.font_size, 1.8 * g.font_size};
  const double indicator_h = 4.6 * g.font_size;
  g.indicator_panel = {m, H - m - indicator_h, left_width, indicator_h};

  // Back view: a title strip on top, then the (y, z) window, floor at the bottom.
  const double title = 1.5 * g.font_size;
  const double view_h = side - title - 0.4 * g.font_size;
  g.back_scale =
      std::min(side / (2.0 * layout.back_view_half_width), view_h / layout.back_view_height);
  g.back_origin = {g.back_view.x + 0.5 * side, g.back_view.y + side - 0.4 * g.font_size};

  // Top view: the robot at the centre of the window under the title strip.
  const double top_h = side - title;
  g.top_scale = std::min(side, top_h) / (2.0 * layout.top_view_radius);
  g.top_origin = {g.top_view.x + 0.5 * side, g.top_view.y + title + 0.5 * top_h};
  return g;
}

}  // namespace bodyfollow::gui
