// The coupled-control region's boundaries (paper Sec. III-D: light-blue dotted lines).
#include <algorithm>
#include <cmath>

#include "draw.hpp"
#include "paint.hpp"

namespace bodyfollow::gui {

void draw_region_edges(const Canvas& c, const CouplingRegion& region,
                       const std::array<RegionEdge, 4>& edges) {
  if (!region.shown) return;
  cairo_t* cr = c.cr;
  const double gap = std::max(4.0, c.g.font_size * 0.35);
  for (const RegionEdge& e : edges) {
    const bool active = (region.active & e.bit) != 0;
    paint::set(cr, paint::kLightBlue, active ? 1.0 : 0.85);
    paint::dotted_line(cr, e.a, e.b, active ? 4.0 : 2.0, active ? gap * 0.7 : gap);
  }
  for (const RegionEdge& e : edges) {
    if ((region.active & e.bit) == 0) continue;
    // The label beside the edge's start: left of a horizontal edge, above a vertical one.
    const double fs = 0.7 * c.g.font_size;
    const bool horizontal = std::abs(e.a.y - e.b.y) < 0.5;
    const double w = paint::text_width(cr, e.label, fs, true);
    const double x = horizontal ? std::min(e.a.x, e.b.x) - w - 0.3 * fs : e.a.x - 0.5 * w;
    const double y = horizontal ? e.a.y + 0.35 * fs : std::min(e.a.y, e.b.y) - 0.3 * fs;
    paint::set(cr, paint::kLightBlue);
    paint::text(cr, x, y, e.label, fs, true);
  }
}

}  // namespace bodyfollow::gui
