#include "safety_arms.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "safety_geometry.hpp"

namespace bodyfollow::core {
namespace {

constexpr int kProjectionPasses = 8;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The clearance a contact of this kind is filtered at.
double clearance_for(const EndEffectorSafetyConfig& config, EndEffectorContact kind) {
  return kind == EndEffectorContact::above_top ? config.top_clearance : config.side_clearance;
}

}  // namespace

bool elbow_alert(const ElbowSafetyConfig& config, const SafetyWorld& world, Side side,
                 bool was_alert, ElbowReport& why) noexcept {
  const Vec3& p_B = world.arms[index(side)].p_B_elbow;
  const Vec3 p_W = to_world(world.X_W_B, p_B);
  why.clearance = kInf;
  for (std::size_t i = 0; i < world.furniture.size(); ++i) {
    const double d = box_contact(world.furniture[i], p_W).distance;
    if (d < why.clearance) {
      why.clearance = d;
      why.source = ObstacleSource::furniture;
      why.index = static_cast<int>(i);
    }
  }
  if (config.use_laser) {
    for (std::size_t i = 0; i < world.laser_points_B.size(); ++i) {
      const PlanarPoint& q = world.laser_points_B[i];
      const double d = std::hypot(q.x - p_B.x, q.y - p_B.y);
      if (d < why.clearance) {  // false for NaN points
        why.clearance = d;
        why.source = ObstacleSource::laser;
        why.index = static_cast<int>(i);
      }
    }
  }
  const double release = config.alert_distance + config.hysteresis;
  why.alert = was_alert ? why.clearance <= release : why.clearance < config.alert_distance;
  return why.alert;
}

void end_effector_blocks(const EndEffectorSafetyConfig& config, const SafetyWorld& world, Side side,
                         MotionBlocks& blocks, bool& torso_down, EndEffectorReport& why) noexcept {
  const Vec3 p_W = to_world(world.X_W_B, world.arms[index(side)].p_B_EE);
  why.clearance = kInf;
  const double db = config.direction_dead_band;
  for (std::size_t i = 0; i < world.furniture.size(); ++i) {
    const SafetyBox& box = world.furniture[i];
    if (over_open_interior(box, p_W)) continue;
    const BoxContact c = box_contact(box, p_W);
    if (c.distance < why.clearance) {
      why.clearance = c.distance;
      why.box = static_cast<int>(i);
      why.contact = c.kind;
      why.toward_W = c.toward;
    }
    const bool beside =
        c.kind == EndEffectorContact::below_edge || c.kind == EndEffectorContact::inside;
    if (beside && c.distance <= config.base_block_distance) {
      const Vec3 u = rotate_to_base(world.X_W_B.yaw, c.toward);
      const double h = std::hypot(u.x, u.y);
      if (h > 0.0) {
        blocks.forward = blocks.forward || u.x / h > db;
        blocks.backward = blocks.backward || u.x / h < -db;
        blocks.left = blocks.left || u.y / h > db;
        blocks.right = blocks.right || u.y / h < -db;
        why.alert = true;
      }
    }
    if (c.kind == EndEffectorContact::above_top && c.distance <= config.torso_block_distance &&
        c.toward.z < -0.5) {
      torso_down = true;
      why.alert = true;
    }
  }
}

Pose filter_end_effector(const EndEffectorSafetyConfig& config, const SafetyWorld& world, Side side,
                         const Pose& target, EndEffectorReport& why) noexcept {
  const double yaw = world.X_W_B.yaw;
  const Vec3& ee_B = world.arms[index(side)].p_B_EE;
  const Vec3 p_W = to_world(world.X_W_B, ee_B);
  const Vec3 d0 =
      rotate_to_world(yaw, {target.p.x - ee_B.x, target.p.y - ee_B.y, target.p.z - ee_B.z});
  if (!finite(d0)) return target;
  Vec3 d = d0;
  const auto near = [&](const SafetyBox& box, BoxContact& c) {
    if (over_open_interior(box, p_W)) return false;
    c = box_contact(box, p_W);
    return c.distance < clearance_for(config, c.kind);
  };
  bool converged = true;
  for (int pass = 0; pass < kProjectionPasses; ++pass) {
    bool changed = false;
    for (std::size_t i = 0; i < world.furniture.size(); ++i) {
      BoxContact c;
      if (!near(world.furniture[i], c)) continue;
      const double toward = dot(d, c.toward);
      if (toward > 0.0) {
        d = {d.x - toward * c.toward.x, d.y - toward * c.toward.y, d.z - toward * c.toward.z};
        changed = true;
        why.alert = true;
        if (why.box < 0 || c.distance < why.clearance) {
          why.box = static_cast<int>(i);
          why.clearance = c.distance;
          why.contact = c.kind;
          why.toward_W = c.toward;
        }
      }
    }
    if (!changed) break;
    if (pass == kProjectionPasses - 1) converged = false;
  }
  if (d.x == d0.x && d.y == d0.y && d.z == d0.z) return target;
  if (!converged) d = {};
  const Vec3 r{d0.x - d.x, d0.y - d.y, d0.z - d.z};
  why.removed = std::sqrt(dot(r, r));
  const Vec3 d_B = rotate_to_base(yaw, d);
  Pose filtered = target;
  filtered.p = {ee_B.x + d_B.x, ee_B.y + d_B.y, ee_B.z + d_B.z};
  return filtered;
}

}  // namespace bodyfollow::core
