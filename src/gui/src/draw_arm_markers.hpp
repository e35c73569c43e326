#pragma once
// Definition of draw_arm_markers (draw.hpp), shared by the back and the top view.
#include "draw.hpp"
#include "paint.hpp"

namespace bodyfollow::gui {

template <class Project>
void draw_arm_markers(const Canvas& c, const DisplaySnapshot& s, Project project) {
  cairo_t* cr = c.cr;
  const MarkerSizes size = marker_sizes(c.g);
  constexpr paint::Colour kRing{1, 1, 1, 0.9};
  for (const ArmDisplay& arm : s.arms) {
    const ArmMarkers& m = arm.markers;
    const Pixel sh = project(m.p_B_shoulder);
    const Pixel el = project(m.p_B_elbow);
    const Pixel wr = project(m.p_B_wrist);
    paint::set(cr, paint::kArmLink, 0.9);
    cairo_move_to(cr, sh.x, sh.y);
    cairo_line_to(cr, el.x, el.y);
    cairo_line_to(cr, wr.x, wr.y);
    cairo_set_line_width(cr, size.link);
    cairo_stroke(cr);
    paint::filled_circle(cr, sh, size.shoulder, paint::kBlue);
    paint::ringed_circle(cr, el, size.joint, arm.elbow_near_obstacle ? paint::kRed : paint::kBlue,
                         kRing);
    paint::ringed_circle(cr, wr, size.joint,
                         arm.end_effector_blocked ? paint::kRed : paint::kOrange, kRing);
  }
}

}  // namespace bodyfollow::gui
