#include "safety_geometry.hpp"

#include <algorithm>

namespace bodyfollow::core {

bool valid_box(const SafetyBox& b) noexcept {
  const bool numbers = std::isfinite(b.center.x) && std::isfinite(b.center.y) &&
                       std::isfinite(b.size.x) && std::isfinite(b.size.y) &&
                       std::isfinite(b.bottom) && std::isfinite(b.top) && std::isfinite(b.wall);
  return numbers && b.size.x >= 0.0 && b.size.y >= 0.0 && b.top >= b.bottom && b.wall >= 0.0;
}

bool over_open_interior(const SafetyBox& b, const Vec3& p) noexcept {
  if (!b.open_top || p.z < b.bottom) return false;
  const double hx = 0.5 * b.size.x - b.wall;
  const double hy = 0.5 * b.size.y - b.wall;
  return hx > 0.0 && hy > 0.0 && std::abs(p.x - b.center.x) < hx && std::abs(p.y - b.center.y) < hy;
}

BoxContact box_contact(const SafetyBox& b, const Vec3& p) noexcept {
  const Vec3 lo{b.center.x - 0.5 * b.size.x, b.center.y - 0.5 * b.size.y, b.bottom};
  const Vec3 hi{b.center.x + 0.5 * b.size.x, b.center.y + 0.5 * b.size.y, b.top};
  const Vec3 q{std::clamp(p.x, lo.x, hi.x), std::clamp(p.y, lo.y, hi.y),
               std::clamp(p.z, lo.z, hi.z)};
  const Vec3 d{q.x - p.x, q.y - p.y, q.z - p.z};
  const double distance = std::sqrt(dot(d, d));
  BoxContact c;
  if (distance > 0.0) {
    c.distance = distance;
    c.toward = {d.x / distance, d.y / distance, d.z / distance};
    c.kind = p.z >= b.top     ? EndEffectorContact::above_top
             : p.z < b.bottom ? EndEffectorContact::under
                              : EndEffectorContact::below_edge;
    return c;
  }
  // Inside (or on the surface): deeper is away from the nearest face.
  const double depths[6] = {p.x - lo.x, hi.x - p.x, p.y - lo.y, hi.y - p.y, p.z - lo.z, hi.z - p.z};
  const Vec3 deeper[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::size_t k = 0;
  for (std::size_t i = 1; i < 6; ++i) {
    if (depths[i] < depths[k]) k = i;
  }
  c.distance = 0.0;
  c.toward = deeper[k];
  c.kind = EndEffectorContact::inside;
  return c;
}

FootprintContact footprint_contact(double a, double b, const PlanarPoint& p) noexcept {
  FootprintContact c;
  const PlanarPoint q{std::clamp(p.x, -a, a), std::clamp(p.y, -b, b)};
  const double dx = p.x - q.x;
  const double dy = p.y - q.y;
  const double d = std::sqrt(dx * dx + dy * dy);
  if (!(d > 0.0)) return c;  // inside the footprint: the robot itself, or noise
  c.outside = true;
  c.clearance = d;
  c.toward = {dx / d, dy / d};
  c.q = q;
  return c;
}

}  // namespace bodyfollow::core
