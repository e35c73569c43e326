// The back view of the mini model (paper Sec. III-B, Fig. "gui" and "obstacles"): torso
// height, its limits and input, the arms, nearby tables and shelf, the coupled region (y, z).
#include <cmath>
#include <cstdio>

#include "draw.hpp"
#include "paint.hpp"

namespace bodyfollow::gui {
namespace {

// Mini-model proportions (m), roughly TIAGo++ OMNI seen from behind.
constexpr double kBaseHalfWidth = 0.27;
constexpr double kBaseHeight = 0.28;
constexpr double kColumnHalfWidth = 0.09;
constexpr double kUpperBodyHalfWidth = 0.17;
constexpr double kUpperBodyLength = 0.42;  // the moving part below torso_lift_link
constexpr double kHeadAbove = 0.10;
constexpr double kHeadRadius = 0.065;
constexpr double kLimitHalfWidth = 0.26;

void rect(cairo_t* cr, Pixel a, Pixel b) {
  cairo_rectangle(cr, std::min(a.x, b.x), std::min(a.y, b.y), std::abs(b.x - a.x),
                  std::abs(b.y - a.y));
}

void draw_furniture(const Canvas& c, const Surroundings& near) {
  cairo_t* cr = c.cr;
  const PixelRect& v = c.g.back_view;
  paint::set(cr, paint::kYellow);
  for (std::size_t i = 0; i < near.table_count && i < kMaxTables; ++i) {
    const double z = near.table_heights[i];
    const Pixel p = c.g.back(0.0, z);
    paint::line(cr, {v.x, p.y}, {v.x + v.w, p.y}, 2.5);
    char label[32];
    std::snprintf(label, sizeof label, "table %.2f m", z);
    paint::text(cr, v.x + 0.03 * v.w, p.y - 0.25 * c.g.font_size, label, 0.7 * c.g.font_size);
  }
  if (near.shelf_near) {
    const Pixel a = c.g.back(near.shelf_y_max, near.shelf_z_min);
    const Pixel b = c.g.back(near.shelf_y_min, near.shelf_z_max);
    paint::set(cr, paint::kYellow);
    rect(cr, a, b);
    cairo_set_line_width(cr, 2.5);
    cairo_stroke(cr);
    for (std::size_t i = 0; i < near.shelf_board_count && i < kMaxShelfBoards; ++i) {
      const Pixel l = c.g.back(near.shelf_y_max, near.shelf_boards[i]);
      const Pixel r = c.g.back(near.shelf_y_min, near.shelf_boards[i]);
      paint::line(cr, l, r, 1.5);
    }
  }
}

void draw_region(const Canvas& c, const CouplingRegion& region) {
  const Pixel tl = c.g.back(region.y_max, region.z_max);
  const Pixel br = c.g.back(region.y_min, region.z_min);
  draw_region_edges(c, region,
                    {{{{tl.x, tl.y}, {br.x, tl.y}, kZMax, "z_max"},
                      {{tl.x, br.y}, {br.x, br.y}, kZMin, "z_min"},
                      {{tl.x, tl.y}, {tl.x, br.y}, kYMax, "y_max"},
                      {{br.x, tl.y}, {br.x, br.y}, kYMin, "y_min"}}});
}

void draw_torso(const Canvas& c, const DisplaySnapshot& s) {
  cairo_t* cr = c.cr;
  const TorsoDisplay& t = s.torso;
  const bool blocked = s.any_end_effector_blocked();
  // Base and the fixed column.
  paint::set(cr, paint::kBody, 0.55);
  rect(cr, c.g.back(kBaseHalfWidth, 0.0), c.g.back(-kBaseHalfWidth, kBaseHeight));
  cairo_fill(cr);
  rect(cr, c.g.back(kColumnHalfWidth, kBaseHeight),
       c.g.back(-kColumnHalfWidth, t.lower_limit_z - kUpperBodyLength + 0.05));
  cairo_fill(cr);
  // The upper body: its top is the torso height; red when an end-effector rule blocks.
  paint::set(cr, blocked ? paint::kRed : paint::kBody, 0.9);
  rect(cr, c.g.back(kUpperBodyHalfWidth, t.top_z - kUpperBodyLength),
       c.g.back(-kUpperBodyHalfWidth, t.top_z));
  cairo_fill(cr);
  paint::filled_circle(cr, c.g.back(0.0, t.top_z + kHeadAbove), kHeadRadius * c.g.back_scale,
                       {paint::kBody.r, paint::kBody.g, paint::kBody.b, 0.9});
  // Limits of the adjustable range.
  paint::set(cr, paint::kRed);
  for (double z : {t.lower_limit_z, t.upper_limit_z}) {
    paint::line(cr, c.g.back(kLimitHalfWidth, z), c.g.back(-kLimitHalfWidth, z), 2.5);
  }
  // Torso input: a red arrow beside the upper body, pointing the commanded way.
  if (t.input != 0) {
    const double dir = t.input > 0 ? 1.0 : -1.0;
    const double y = -(kUpperBodyHalfWidth + 0.14);
    const double z0 = t.top_z - 0.5 * kUpperBodyLength;
    paint::set(cr, paint::kRed);
    paint::arrow(cr, c.g.back(y, z0 - dir * 0.12), c.g.back(y, z0 + dir * 0.16), 4.0,
                 0.9 * c.g.font_size);
    paint::arrow(cr, c.g.back(-y, z0 - dir * 0.12), c.g.back(-y, z0 + dir * 0.16), 4.0,
                 0.9 * c.g.font_size);
  }
}

}  // namespace

MarkerSizes marker_sizes(const ViewGeometry& g) {
  const double unit = g.font_size / 16.0;
  return {3.0 * unit, 7.0 * unit, 2.0 * unit};
}

void draw_back_view(const Canvas& c, const DisplaySnapshot& s) {
  cairo_t* cr = c.cr;
  const PixelRect& v = c.g.back_view;
  paint::panel(cr, v, c.layout.panel_opacity);
  paint::set(cr, paint::kText);
  paint::text(cr, v.x + 0.4 * c.g.font_size, v.y + 1.15 * c.g.font_size, "BACK VIEW",
              0.8 * c.g.font_size, true);
  cairo_save(cr);
  cairo_rectangle(cr, v.x, v.y, v.w, v.h);
  cairo_clip(cr);
  // Floor.
  paint::set(cr, paint::kDimText, 0.6);
  paint::line(cr, {v.x, c.g.back_origin.y}, {v.x + v.w, c.g.back_origin.y}, 1.0);
  draw_furniture(c, s.surroundings);
  draw_region(c, s.region);
  draw_torso(c, s);
  draw_arm_markers(c, s, [&](const Point3& p) { return c.g.back(p.y, p.z); });
  cairo_restore(cr);
}

}  // namespace bodyfollow::gui
