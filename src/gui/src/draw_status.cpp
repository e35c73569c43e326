// Text panels: arm control states and grippers, the task timer, the coupled-control indicator.
#include <cmath>
#include <cstdio>

#include "draw.hpp"
#include "paint.hpp"

namespace bodyfollow::gui {
namespace {

paint::Colour control_colour(ArmControl control) {
  switch (control) {
    case ArmControl::active:
      return paint::kGreen;
    case ArmControl::paused:
      return paint::kAmber;
    case ArmControl::homing:
      return paint::kCyan;
  }
  return paint::kGray;
}

paint::Colour mode_colour(ChannelModeDisplay mode) {
  switch (mode) {
    case ChannelModeDisplay::baseline:
      return paint::kDimText;
    case ChannelModeDisplay::coupled:
      return paint::kLightBlue;
    case ChannelModeDisplay::both:
      return paint::kGreen;
  }
  return paint::kGray;
}

template <class E, std::size_t N>
std::string_view name_of(E value, const std::array<std::string_view, N>& names) {
  const auto i = static_cast<std::size_t>(value);
  return i < N ? names[i] : std::string_view("?");
}

}  // namespace

void draw_arm_panel(const Canvas& c, const DisplaySnapshot& s) {
  cairo_t* cr = c.cr;
  const PixelRect& r = c.g.arm_panel;
  const double fs = c.g.font_size;
  paint::panel(cr, r, c.layout.panel_opacity);
  const char* labels[] = {"LEFT ARM", "RIGHT ARM"};
  for (std::size_t i = 0; i < 2; ++i) {
    const ArmDisplay& arm = s.arms[i];
    const double y = r.y + (1.35 + 1.45 * static_cast<double>(i)) * fs;
    double x = r.x + 0.5 * fs;
    paint::set(cr, paint::kText);
    paint::text(cr, x, y, labels[i], 0.85 * fs, true);
    x += 5.6 * fs;
    paint::set(cr, control_colour(arm.control));
    x += paint::text(cr, x, y, name_of(arm.control, kArmControlNames), 0.85 * fs, true);
    x = std::max(x + 0.8 * fs, r.x + 10.8 * fs);
    paint::set(cr, paint::kDimText);
    x += paint::text(cr, x, y, "gripper ", 0.75 * fs);
    paint::set(cr, arm.gripper == GripperState::closed ? paint::kOrange : paint::kText);
    paint::text(cr, x, y, name_of(arm.gripper, kGripperNames), 0.75 * fs, true);
  }
}

void draw_timer(const Canvas& c, const DisplaySnapshot& s) {
  cairo_t* cr = c.cr;
  const PixelRect& r = c.g.timer_panel;
  const double fs = c.g.font_size;
  paint::panel(cr, r, c.layout.panel_opacity);
  const double elapsed = std::max(0.0, s.task_elapsed_s);
  const bool over = elapsed > c.layout.task_time_limit;
  char label[48];
  std::snprintf(label, sizeof label, "TIME %3.0f / %.0f s", std::floor(elapsed),
                c.layout.task_time_limit);
  paint::set(cr, over ? paint::kRed : paint::kText);
  paint::text(cr, r.x + 0.5 * fs, r.y + 1.25 * fs, label, 0.85 * fs, true);
}

void draw_indicator(const Canvas& c, const DisplaySnapshot& s) {
  cairo_t* cr = c.cr;
  const PixelRect& r = c.g.indicator_panel;
  const double fs = c.g.font_size;
  const CouplingIndicator& ind = s.indicator;
  paint::panel(cr, r, c.layout.panel_opacity);
  double x = r.x + 0.5 * fs;
  const double y1 = r.y + 1.3 * fs;
  if (ind.rule.empty()) {
    paint::set(cr, paint::kDimText);
    paint::text(cr, x, y1, "No coupled motion", 0.9 * fs, true);
  } else {
    paint::set(cr, paint::kLightBlue);
    x += paint::text(cr, x, y1, "NOW  ", 0.9 * fs, true);
    paint::set(cr, paint::kText);
    paint::text(cr, x, y1, ind.rule.view(), 0.9 * fs, true);
  }
  if (!ind.reason.empty()) {
    paint::set(cr, paint::kText);
    paint::text(cr, r.x + 0.5 * fs, r.y + 2.5 * fs, ind.reason.view(), 0.8 * fs);
  }
  // Per-channel modes.
  struct Channel {
    const char* label;
    ChannelModeDisplay mode;
  };
  const Channel channels[] = {{"torso ", ind.torso},
                              {"rotation ", ind.base_rotation},
                              {"fwd/back ", ind.base_forward_backward},
                              {"sideways ", ind.base_sideways}};
  x = r.x + 0.5 * fs;
  const double y3 = r.y + 3.9 * fs;
  for (const Channel& ch : channels) {
    paint::set(cr, paint::kDimText);
    x += paint::text(cr, x, y3, ch.label, 0.75 * fs);
    paint::set(cr, mode_colour(ch.mode));
    x += paint::text(cr, x, y3, name_of(ch.mode, kChannelModeDisplayNames), 0.75 * fs, true);
    x += 1.2 * fs;
  }
}

}  // namespace bodyfollow::gui
