#pragma once
// Cairo drawing helpers and the display's colours (internal to the gui module).
#include <cairo.h>

#include <string_view>

#include "bodyfollow/gui/view_geometry.hpp"

namespace bodyfollow::gui::paint {

struct Colour {
  double r = 0.0, g = 0.0, b = 0.0, a = 1.0;
};

// Colours named by the paper (Sec. III-B, III-D).
inline constexpr Colour kBlue{0.20, 0.50, 1.00};          // shoulders, elbows
inline constexpr Colour kOrange{1.00, 0.55, 0.05};        // wrists
inline constexpr Colour kRed{0.95, 0.12, 0.12};           // inputs, limits, alerts
inline constexpr Colour kGreen{0.20, 0.78, 0.30};         // base in fast mode
inline constexpr Colour kGray{0.55, 0.55, 0.55};          // base in slow mode
inline constexpr Colour kPurple{0.62, 0.32, 0.88, 0.38};  // fast region (fill)
inline constexpr Colour kPurpleEdge{0.70, 0.40, 0.95};
inline constexpr Colour kLightBlue{0.55, 0.85, 1.00};  // coupled-control region
inline constexpr Colour kYellow{1.00, 0.88, 0.10};     // tables, shelf
// Ours: the robot body, text and the panels.
inline constexpr Colour kBody{0.82, 0.84, 0.86};
inline constexpr Colour kArmLink{0.92, 0.92, 0.92};
inline constexpr Colour kText{0.96, 0.96, 0.96};
inline constexpr Colour kDimText{0.75, 0.78, 0.80};
inline constexpr Colour kAmber{1.00, 0.70, 0.15};
inline constexpr Colour kCyan{0.30, 0.85, 0.85};

void set(cairo_t* cr, Colour c);
void set(cairo_t* cr, Colour c, double alpha);
void panel(cairo_t* cr, const PixelRect& r, double opacity);
void filled_circle(cairo_t* cr, Pixel p, double radius, Colour fill);
void ringed_circle(cairo_t* cr, Pixel p, double radius, Colour fill, Colour ring);
void line(cairo_t* cr, Pixel a, Pixel b, double width);
void dotted_line(cairo_t* cr, Pixel a, Pixel b, double width, double dot_gap);
// A straight arrow from `from` to `to` with a filled head of size `head`.
void arrow(cairo_t* cr, Pixel from, Pixel to, double width, double head);
// An arc arrow around `centre` of `radius`, from angle a0 to a1 (rad, screen angles,
// clockwise-positive because screen y points down); head at a1.
void arc_arrow(cairo_t* cr, Pixel centre, double radius, double a0, double a1, double width,
               double head);
// Text with its left baseline at (x, y); returns the advance width.
double text(cairo_t* cr, double x, double y, std::string_view s, double size, bool bold = false);
double text_width(cairo_t* cr, std::string_view s, double size, bool bold = false);

}  // namespace bodyfollow::gui::paint
