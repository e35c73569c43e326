#include "safety_base.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "safety_geometry.hpp"

namespace bodyfollow::core {
namespace {

constexpr int kProjectionPasses = 8;
constexpr double kTolerance = 1e-12;

double cap(double x, double limit, bool& capped) {
  if (!std::isfinite(x)) {
    capped = true;
    return 0.0;
  }
  if (std::abs(x) > limit) {
    capped = true;
    return std::copysign(limit, x);
  }
  return x;
}

double unblocked(double x, bool positive_blocked, bool negative_blocked, bool& blocked) {
  if ((x > 0.0 && positive_blocked) || (x < 0.0 && negative_blocked)) {
    blocked = true;
    return 0.0;
  }
  return x;
}

// Rate at which rotation wz = 1 moves footprint point q toward direction n.
double sweep(const LaserCandidate& c) {
  return -c.q.y * c.toward.x + c.q.x * c.toward.y;
}

// A point is shadowed when a nearer point (smaller clearance) lies within `radius` of it. The
// points come in scan order, so a surface's points are neighbours: the search runs outward
// from each point and stops at the first shadowing one, which for most points is a few places
// away. Only a surface's nearest points search the whole scan (the same answer as comparing
// every pair, at a fraction of the cost near furniture, where hundreds of points are near).
void mark_shadowed(std::span<LaserCandidate> near, double radius) noexcept {
  const double r2 = radius * radius;
  const auto n = static_cast<std::ptrdiff_t>(near.size());
  const auto shadows = [&](const LaserCandidate& a, std::ptrdiff_t j) {
    const LaserCandidate& b = near[static_cast<std::size_t>(j)];
    const double dx = a.p.x - b.p.x;
    const double dy = a.p.y - b.p.y;
    return b.clearance < a.clearance && dx * dx + dy * dy < r2;
  };
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    LaserCandidate& a = near[static_cast<std::size_t>(i)];
    for (std::ptrdiff_t d = 1; !a.shadowed && (i - d >= 0 || i + d < n); ++d) {
      a.shadowed = (i - d >= 0 && shadows(a, i - d)) || (i + d < n && shadows(a, i + d));
    }
  }
}

}  // namespace

BaseSpeedMode speed_mode(const SpeedModeConfig& config, const SafetyWorld& world,
                         BaseSpeedMode previous, SpeedModeReport& why) noexcept {
  why.region_known = world.has_fast_region;
  if (!world.has_fast_region) {
    why.mode = config.fast_without_region ? BaseSpeedMode::fast : BaseSpeedMode::slow;
    return why.mode;
  }
  const SafetyRegion& r = world.fast_region;
  const double x = world.X_W_B.x;
  const double y = world.X_W_B.y;
  why.inside_by = std::min({x - r.min.x, r.max.x - x, y - r.min.y, r.max.y - y});
  const double needed = previous == BaseSpeedMode::fast ? 0.0 : config.hysteresis;
  // A NaN comparison is false: slow.
  why.mode = why.inside_by >= needed ? BaseSpeedMode::fast : BaseSpeedMode::slow;
  return why.mode;
}

double damping_share(const BaseSafetyConfig& config, double clearance) noexcept {
  const double span = config.slow_distance - config.stop_distance;
  return std::clamp((clearance - config.stop_distance) / span, 0.0, 1.0);
}

BaseTwist filter_base(const BaseSafetyConfig& config, const SafetyWorld& world,
                      const MotionBlocks& blocks, const BaseTwist& requested,
                      std::span<LaserCandidate> scratch, BaseSafetyReport& why) noexcept {
  why.requested = requested;
  BaseTwist v;
  v.vx = unblocked(requested.vx, blocks.forward, blocks.backward, why.blocked);
  v.vy = unblocked(requested.vy, blocks.left, blocks.right, why.blocked);
  v.wz = unblocked(requested.wz, blocks.turn_left, blocks.turn_right, why.blocked);
  v.vx = cap(v.vx, config.max_linear_speed, why.capped);
  v.vy = cap(v.vy, config.max_linear_speed, why.capped);
  v.wz = cap(v.wz, config.max_angular_speed, why.capped);
  const BaseTwist v0 = v;

  // The points within the slow distance.
  why.nearest_clearance = std::numeric_limits<double>::infinity();
  std::size_t n = 0;
  bool overflow = false;
  for (const PlanarPoint& p : world.laser_points_B) {
    const FootprintContact c = std::isfinite(p.x) && std::isfinite(p.y)
                                   ? footprint_contact(config.half_length, config.half_width, p)
                                   : FootprintContact{};
    if (!c.outside) {
      ++why.points_ignored;
      continue;
    }
    ++why.points_used;
    if (c.clearance < why.nearest_clearance) {
      why.nearest_clearance = c.clearance;
      why.nearest_point_B = p;
    }
    if (c.clearance >= config.slow_distance) continue;
    if (n == scratch.size()) {
      overflow = true;
      continue;
    }
    scratch[n++] = {p, c.clearance, c.toward, c.q, false};
  }
  const std::span<LaserCandidate> near = scratch.first(n);
  if (overflow) {
    why.fallback = true;
    v = {};
  }

  // Each surface's nearest points constrain; the rest of a surface is shadowed by them.
  mark_shadowed(near, config.surface_radius);

  // Rotation: the smallest share over the points the requested rotation sweeps toward.
  double rotation_share = 1.0;
  for (const LaserCandidate& a : near) {
    if (!a.shadowed && v.wz * sweep(a) > 0.0) {
      rotation_share = std::min(rotation_share, damping_share(config, a.clearance));
    }
  }
  v.wz *= rotation_share;

  // Translation: v . n_i <= s_i * max(0, v0 . n_i) for every constraining point, by
  // repeated projection.
  const auto excess = [&](const LaserCandidate& c, const BaseTwist& u) {
    const double allowed =
        damping_share(config, c.clearance) * std::max(0.0, v0.vx * c.toward.x + v0.vy * c.toward.y);
    return u.vx * c.toward.x + u.vy * c.toward.y - allowed;
  };
  if (v.vx != 0.0 || v.vy != 0.0) {
    for (int pass = 0; pass < kProjectionPasses; ++pass) {
      bool changed = false;
      for (const LaserCandidate& a : near) {
        if (a.shadowed) continue;
        const double e = excess(a, v);
        if (e > kTolerance) {
          v.vx -= e * a.toward.x;
          v.vy -= e * a.toward.y;
          changed = true;
        }
      }
      if (!changed) break;
    }
    bool met = true;
    for (const LaserCandidate& a : near) {
      if (!a.shadowed && excess(a, v) > 1e-9) met = false;
    }
    if (!met) {
      v.vx = 0.0;
      v.vy = 0.0;
      why.fallback = true;
    }
  }
  why.damped = v.vx != v0.vx || v.vy != v0.vy || v.wz != v0.wz;
  why.stopped = why.damped && why.nearest_clearance <= config.stop_distance;
  why.commanded = v;
  return v;
}

}  // namespace bodyfollow::core
