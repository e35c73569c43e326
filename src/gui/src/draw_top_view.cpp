// The top view of the mini model (paper Sec. III-B): base speed mode and the purple fast
// region, base input arrows, the LiDAR mini-map, the arms, the coupled region (x, y).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "draw.hpp"
#include "paint.hpp"

namespace bodyfollow::gui {
namespace {

constexpr double kBaseHalfLength = 0.32;  // m, x
constexpr double kBaseHalfWidth = 0.28;   // m, y
constexpr double kTorsoFront = 0.06;
constexpr double kTorsoBack = -0.20;
constexpr double kTorsoHalfWidth = 0.17;

void polygon_path(const Canvas& c, const Polygon2& poly) {
  const std::size_t n = std::min(poly.count, kMaxRegionPoints);
  for (std::size_t i = 0; i < n; ++i) {
    const Pixel p = c.g.top(poly.points[i].x, poly.points[i].y);
    if (i == 0) {
      cairo_move_to(c.cr, p.x, p.y);
    } else {
      cairo_line_to(c.cr, p.x, p.y);
    }
  }
  cairo_close_path(c.cr);
}

void box_path(const Canvas& c, double x0, double x1, double y0, double y1) {
  const Pixel a = c.g.top(x1, y1);
  const Pixel b = c.g.top(x0, y0);
  cairo_rectangle(c.cr, a.x, a.y, b.x - a.x, b.y - a.y);
}

void draw_fast_region(const Canvas& c, const BaseDisplay& base) {
  if (base.fast_region.count < 3) return;
  polygon_path(c, base.fast_region);
  paint::set(c.cr, paint::kPurple);
  cairo_fill_preserve(c.cr);
  paint::set(c.cr, paint::kPurpleEdge);
  cairo_set_line_width(c.cr, 2.0);
  cairo_stroke(c.cr);
}

// Sector i is centred on +x rotated counter-clockwise by i * 45 degrees (seen from above).
// On screen, robot angle phi maps to screen angle -(phi + pi/2) (x up, y left, y down).
double screen_angle(double phi) {
  return -(phi + std::numbers::pi / 2.0);
}

void draw_minimap(const Canvas& c, const Surroundings& near) {
  cairo_t* cr = c.cr;
  const Pixel o = c.g.top_origin;
  const double near_ring = c.layout.minimap_near_ring;
  const double warn_ring = c.layout.minimap_warn_ring;
  // Warning rings.
  for (double r : {near_ring, warn_ring}) {
    cairo_new_sub_path(cr);
    cairo_arc(cr, o.x, o.y, r * c.g.top_scale, 0, 2 * std::numbers::pi);
    paint::set(cr, r == near_ring ? paint::kRed : paint::kDimText, 0.45);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
  }
  // Sectors: a wedge up to the closest obstacle, red when inside the near ring.
  const double half = std::numbers::pi / kLidarSectors;
  for (int i = 0; i < kLidarSectors; ++i) {
    const double d = near.sector_distance[static_cast<std::size_t>(i)];
    if (!std::isfinite(d) || d > c.layout.top_view_radius) continue;
    const double phi = 2.0 * std::numbers::pi * i / kLidarSectors;
    // Screen angles run clockwise, so the robot's [phi - half, phi + half] becomes
    // [screen(phi + half), screen(phi - half)].
    const double a0 = screen_angle(phi + half);
    const double a1 = screen_angle(phi - half);
    const bool too_close = d < near_ring;
    const paint::Colour colour =
        too_close ? paint::kRed : (d < warn_ring ? paint::kAmber : paint::kDimText);
    cairo_move_to(cr, o.x, o.y);
    cairo_arc(cr, o.x, o.y, d * c.g.top_scale, a0, a1);
    cairo_close_path(cr);
    paint::set(cr, colour, too_close ? 0.45 : 0.18);
    cairo_fill(cr);
    cairo_new_sub_path(cr);
    cairo_arc(cr, o.x, o.y, d * c.g.top_scale, a0, a1);
    paint::set(cr, colour);
    cairo_set_line_width(cr, too_close ? 4.0 : 2.5);
    cairo_stroke(cr);
  }
  // Laser points, one path per colour (one fill each is far cheaper than one per point).
  const std::size_t n = std::min(near.laser_point_count, kMaxLaserPoints);
  for (const bool close_pass : {false, true}) {
    for (std::size_t i = 0; i < n; ++i) {
      const Point2 p = near.laser_points[i];
      if ((std::hypot(p.x, p.y) < near_ring) != close_pass) continue;
      const Pixel q = c.g.top(p.x, p.y);
      cairo_rectangle(cr, q.x - 1.25, q.y - 1.25, 2.5, 2.5);
    }
    paint::set(cr, close_pass ? paint::kRed : paint::kText, 0.9);
    cairo_fill(cr);
  }
}

void draw_region(const Canvas& c, const CouplingRegion& region) {
  const Pixel tl = c.g.top(region.x_max, region.y_max);
  const Pixel br = c.g.top(region.x_min, region.y_min);
  draw_region_edges(c, region,
                    {{{{tl.x, tl.y}, {br.x, tl.y}, kXMax, "x_max"},
                      {{tl.x, br.y}, {br.x, br.y}, kXMin, "x_min"},
                      {{tl.x, tl.y}, {tl.x, br.y}, kYMax, "y_max"},
                      {{br.x, tl.y}, {br.x, br.y}, kYMin, "y_min"}}});
}

void draw_base(const Canvas& c, const DisplaySnapshot& s) {
  cairo_t* cr = c.cr;
  const bool fast = s.base.mode == BaseSpeedMode::fast;
  box_path(c, -kBaseHalfLength, kBaseHalfLength, -kBaseHalfWidth, kBaseHalfWidth);
  paint::set(cr, fast ? paint::kGreen : paint::kGray, 0.95);
  cairo_fill_preserve(cr);
  paint::set(cr, {1, 1, 1, 0.8});
  cairo_set_line_width(cr, 1.5);
  cairo_stroke(cr);
  // Torso links seen from above: red when an end-effector rule blocks motion.
  box_path(c, kTorsoBack, kTorsoFront, -kTorsoHalfWidth, kTorsoHalfWidth);
  paint::set(cr, s.any_end_effector_blocked() ? paint::kRed : paint::kBody);
  cairo_fill(cr);
  // Which way is forward.
  const Pixel tip = c.g.top(kBaseHalfLength - 0.02, 0.0);
  const Pixel l = c.g.top(kBaseHalfLength - 0.14, 0.08);
  const Pixel r = c.g.top(kBaseHalfLength - 0.14, -0.08);
  cairo_move_to(cr, tip.x, tip.y);
  cairo_line_to(cr, l.x, l.y);
  cairo_line_to(cr, r.x, r.y);
  cairo_close_path(cr);
  paint::set(cr, {0.1, 0.1, 0.1, 0.7});
  cairo_fill(cr);
}

void draw_base_input(const Canvas& c, const BaseDisplay& base) {
  cairo_t* cr = c.cr;
  paint::set(cr, paint::kRed);
  const double head = 1.0 * c.g.font_size;
  const double n = std::hypot(base.input_vx, base.input_vy);
  if (n > 0.0) {
    const double ux = base.input_vx / n, uy = base.input_vy / n;
    const double r0 = 0.42, r1 = 0.85;
    paint::arrow(cr, c.g.top(r0 * ux, r0 * uy), c.g.top(r1 * ux, r1 * uy), 5.0, head);
  }
  if (base.input_wz != 0.0) {
    // Curved arrows beside the base's left and right sides (clear of the front, where the
    // nearest obstacles usually are), turning the commanded way: counter-clockwise seen from
    // above is counter-clockwise on screen, i.e. decreasing screen angle.
    const double radius = 0.50 * c.g.top_scale;
    const double sweep = 0.6 * (base.input_wz > 0 ? -1.0 : 1.0);
    for (double centre : {0.0, std::numbers::pi}) {
      paint::arc_arrow(cr, c.g.top_origin, radius, centre - sweep / 2, centre + sweep / 2, 4.0,
                       head);
    }
  }
}

}  // namespace

void draw_top_view(const Canvas& c, const DisplaySnapshot& s) {
  cairo_t* cr = c.cr;
  const PixelRect& v = c.g.top_view;
  paint::panel(cr, v, c.layout.panel_opacity);
  const double fs = c.g.font_size;
  paint::set(cr, paint::kText);
  paint::text(cr, v.x + 0.4 * fs, v.y + 1.15 * fs, "TOP VIEW", 0.8 * fs, true);
  const bool fast = s.base.mode == BaseSpeedMode::fast;
  const char* mode = fast ? "FAST" : "SLOW";
  const double w = paint::text_width(cr, mode, 0.8 * fs, true);
  paint::set(cr, fast ? paint::kGreen : paint::kGray);
  paint::text(cr, v.x + v.w - w - 0.5 * fs, v.y + 1.15 * fs, mode, 0.8 * fs, true);
  cairo_save(cr);
  cairo_rectangle(cr, v.x, v.y + 1.5 * fs, v.w, v.h - 1.5 * fs);
  cairo_clip(cr);
  draw_fast_region(c, s.base);
  draw_minimap(c, s.surroundings);
  draw_region(c, s.region);
  draw_base(c, s);
  draw_base_input(c, s.base);
  draw_arm_markers(c, s, [&](const Point3& p) { return c.g.top(p.x, p.y); });
  cairo_restore(cr);
}

}  // namespace bodyfollow::gui
