#include "paint.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace bodyfollow::gui::paint {
namespace {

constexpr const char* kFont = "DejaVu Sans";  // installed on Debian with fontconfig

void select_font(cairo_t* cr, double size, bool bold) {
  cairo_select_font_face(cr, kFont, CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

// Text shorter than this is drawn from a stack buffer (Cairo wants a null-terminated string).
constexpr std::size_t kMaxText = 256;

}  // namespace

void set(cairo_t* cr, Colour c) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a);
}
void set(cairo_t* cr, Colour c, double alpha) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
}

void panel(cairo_t* cr, const PixelRect& r, double opacity) {
  const double radius = std::min(r.w, r.h) * 0.05;
  cairo_new_sub_path(cr);
  cairo_arc(cr, r.x + r.w - radius, r.y + radius, radius, -std::numbers::pi / 2, 0);
  cairo_arc(cr, r.x + r.w - radius, r.y + r.h - radius, radius, 0, std::numbers::pi / 2);
  cairo_arc(cr, r.x + radius, r.y + r.h - radius, radius, std::numbers::pi / 2, std::numbers::pi);
  cairo_arc(cr, r.x + radius, r.y + radius, radius, std::numbers::pi, 1.5 * std::numbers::pi);
  cairo_close_path(cr);
  cairo_set_source_rgba(cr, 0.06, 0.07, 0.09, opacity);
  cairo_fill(cr);
}

void filled_circle(cairo_t* cr, Pixel p, double radius, Colour fill) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, p.x, p.y, radius, 0, 2 * std::numbers::pi);
  set(cr, fill);
  cairo_fill(cr);
}

void ringed_circle(cairo_t* cr, Pixel p, double radius, Colour fill, Colour ring) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, p.x, p.y, radius, 0, 2 * std::numbers::pi);
  set(cr, fill);
  cairo_fill_preserve(cr);
  set(cr, ring);
  cairo_set_line_width(cr, std::max(1.0, radius * 0.22));
  cairo_stroke(cr);
}

void line(cairo_t* cr, Pixel a, Pixel b, double width) {
  cairo_move_to(cr, a.x, a.y);
  cairo_line_to(cr, b.x, b.y);
  cairo_set_line_width(cr, width);
  cairo_stroke(cr);
}

void dotted_line(cairo_t* cr, Pixel a, Pixel b, double width, double dot_gap) {
  const std::array<double, 2> dashes{0.0, dot_gap};  // zero-length dashes with round caps
  cairo_save(cr);
  cairo_set_dash(cr, dashes.data(), 2, 0.0);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  line(cr, a, b, width);
  cairo_restore(cr);
}

namespace {
void arrow_head(cairo_t* cr, Pixel tip, double dx, double dy, double head) {
  const double n = std::hypot(dx, dy);
  if (n <= 0.0) return;
  const double ux = dx / n, uy = dy / n;
  cairo_move_to(cr, tip.x, tip.y);
  cairo_line_to(cr, tip.x - head * ux + 0.6 * head * uy, tip.y - head * uy - 0.6 * head * ux);
  cairo_line_to(cr, tip.x - head * ux - 0.6 * head * uy, tip.y - head * uy + 0.6 * head * ux);
  cairo_close_path(cr);
  cairo_fill(cr);
}
}  // namespace

void arrow(cairo_t* cr, Pixel from, Pixel to, double width, double head) {
  const double dx = to.x - from.x, dy = to.y - from.y;
  const double n = std::hypot(dx, dy);
  if (n <= 0.0) return;
  // Stop the shaft under the head so its square end does not poke through the tip.
  const double shaft = std::max(0.0, n - 0.8 * head) / n;
  line(cr, from, {from.x + dx * shaft, from.y + dy * shaft}, width);
  arrow_head(cr, to, dx, dy, head);
}

void arc_arrow(cairo_t* cr, Pixel centre, double radius, double a0, double a1, double width,
               double head) {
  const double sweep = a1 - a0;
  const double back = (head * 0.8) / radius * (sweep > 0 ? 1.0 : -1.0);
  cairo_new_sub_path(cr);
  if (sweep > 0) {
    cairo_arc(cr, centre.x, centre.y, radius, a0, a1 - back);
  } else {
    cairo_arc_negative(cr, centre.x, centre.y, radius, a0, a1 - back);
  }
  cairo_set_line_width(cr, width);
  cairo_stroke(cr);
  const Pixel tip{centre.x + radius * std::cos(a1), centre.y + radius * std::sin(a1)};
  // Tangent direction at a1 in the direction of travel.
  const double s = sweep > 0 ? 1.0 : -1.0;
  arrow_head(cr, tip, -std::sin(a1) * s, std::cos(a1) * s, head);
}

double text(cairo_t* cr, double x, double y, std::string_view s, double size, bool bold) {
  std::array<char, kMaxText> buffer{};
  const std::size_t n = std::min(s.size(), kMaxText - 1);
  s.copy(buffer.data(), n);
  select_font(cr, size, bold);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, buffer.data(), &extents);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, buffer.data());
  return extents.x_advance;
}

double text_width(cairo_t* cr, std::string_view s, double size, bool bold) {
  std::array<char, kMaxText> buffer{};
  const std::size_t n = std::min(s.size(), kMaxText - 1);
  s.copy(buffer.data(), n);
  select_font(cr, size, bold);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, buffer.data(), &extents);
  return extents.x_advance;
}

}  // namespace bodyfollow::gui::paint
