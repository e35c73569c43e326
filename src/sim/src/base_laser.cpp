#include "bodyfollow/sim/base_laser.hpp"

#include <cmath>
#include <limits>

#include "bodyfollow/sim/mujoco_model.hpp"
#include "bodyfollow/sim/robot_mjcf.hpp"

namespace bodyfollow::sim {
namespace {

// The geoms mj_ray skips whatever the pose: the robot's group (the only group the lasers
// exclude), and geoms made invisible by their colour or their material's (as mj_ray does).
bool ray_visible(const mjModel& m, int g) {
  if (m.geom_group[g] == kRobotGeomGroup) return false;
  const int material = m.geom_matid[g];
  const float alpha = material >= 0 ? m.mat_rgba[4 * material + 3] : m.geom_rgba[4 * g + 3];
  return alpha != 0.0f;
}

}  // namespace

BaseLaser::BaseLaser(const mjModel& model, std::string_view link, const LaserConfig& config)
    : body_(require_id(model, mjOBJ_BODY, link)), config_(config) {
  for (int g = 0; g < model.ngeom; ++g) {
    if (ray_visible(model, g)) visible_.push_back(g);
  }
  candidates_.reserve(visible_.size());
}

void BaseLaser::select_candidates(const mjModel& model, const mjData& data) {
  const mjtNum* p_WL = data.xpos + 3 * body_;
  const mjtNum* R_WL = data.xmat + 9 * body_;  // row-major: the link's z axis is column 2
  const mjtNum normal[3] = {R_WL[2], R_WL[5], R_WL[8]};
  candidates_.clear();  // keeps the capacity: no allocation
  for (int g : visible_) {
    const mjtNum bound = model.geom_rbound[g];
    // Planes have no bounding sphere, and a height field's is not relied on: keep them.
    if (bound <= 0.0 || model.geom_type[g] == mjGEOM_HFIELD) {
      candidates_.push_back(g);
      continue;
    }
    const mjtNum* c = data.geom_xpos + 3 * g;
    const mjtNum height =
        normal[0] * (c[0] - p_WL[0]) + normal[1] * (c[1] - p_WL[1]) + normal[2] * (c[2] - p_WL[2]);
    if (std::abs(height) <= bound) candidates_.push_back(g);
  }
}

double BaseLaser::cast(const mjModel& model, const mjData& data, const mjtNum origin[3],
                       const mjtNum direction[3], int& geom) const {
  // mj_ray's loop over the candidates: the nearest non-negative distance, the first geom on a
  // tie; meshes and height fields by their own tests, as mj_ray dispatches them.
  double nearest = -1.0;
  geom = -1;
  for (int g : candidates_) {
    const int type = model.geom_type[g];
    double d = 0.0;
    if (type == mjGEOM_MESH) {
      d = mj_rayMesh(&model, &data, g, origin, direction);
    } else if (type == mjGEOM_HFIELD) {
      d = mj_rayHfield(&model, &data, g, origin, direction);
    } else {
      d = mju_rayGeom(data.geom_xpos + 3 * g, data.geom_xmat + 9 * g, model.geom_size + 3 * g,
                      origin, direction, type);
    }
    if (d >= 0.0 && (d < nearest || nearest < 0.0)) {
      nearest = d;
      geom = g;
    }
  }
  return nearest;
}

void BaseLaser::scan(const mjModel& model, const mjData& data, double stamp, std::mt19937_64& rng,
                     core::LaserScan& out) {
  const auto rays = static_cast<std::size_t>(config_.rays);
  out.ranges.resize(rays);  // allocates only on the first scan
  out.stamp = stamp;
  out.angle_min = -config_.field_of_view / 2.0;
  out.angle_increment = config_.field_of_view / static_cast<double>(config_.rays - 1);
  out.range_min = config_.range_min;
  out.range_max = config_.range_max;

  select_candidates(model, data);
  const mjtNum* p_WL = data.xpos + 3 * body_;
  const mjtNum* R_WL = data.xmat + 9 * body_;  // row-major
  std::normal_distribution<double> noise(0.0, config_.noise_stddev);
  for (std::size_t i = 0; i < rays; ++i) {
    const double angle = out.angle_min + static_cast<double>(i) * out.angle_increment;
    const double c = std::cos(angle);
    const double s = std::sin(angle);
    // Ray direction in world: R_WL · (cos a, sin a, 0).
    const mjtNum direction[3] = {R_WL[0] * c + R_WL[1] * s, R_WL[3] * c + R_WL[4] * s,
                                 R_WL[6] * c + R_WL[7] * s};
    int geom = -1;
    double range = cast(model, data, p_WL, direction, geom);
    if (config_.noise_stddev > 0.0 && range >= 0.0) range += noise(rng);
    const bool hit = range >= config_.range_min && range <= config_.range_max;
    out.ranges[i] = hit ? static_cast<float>(range) : std::numeric_limits<float>::infinity();
  }
}

}  // namespace bodyfollow::sim
