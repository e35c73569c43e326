#include "bodyfollow/sim/base_laser.hpp"

#include <cmath>
#include <limits>

#include "bodyfollow/sim/mujoco_model.hpp"
#include "bodyfollow/sim/robot_mjcf.hpp"

namespace bodyfollow::sim {

BaseLaser::BaseLaser(const mjModel& model, std::string_view link, const LaserConfig& config)
    : body_(require_id(model, mjOBJ_BODY, link)), config_(config) {}

void BaseLaser::scan(const mjModel& model, const mjData& data, double stamp, std::mt19937_64& rng,
                     core::LaserScan& out) const {
  const auto rays = static_cast<std::size_t>(config_.rays);
  out.ranges.resize(rays);  // allocates only on the first scan
  out.stamp = stamp;
  out.angle_min = -config_.field_of_view / 2.0;
  out.angle_increment = config_.field_of_view / static_cast<double>(config_.rays - 1);
  out.range_min = config_.range_min;
  out.range_max = config_.range_max;

  // Every group but the robot's.
  mjtByte groups[mjNGROUP];
  for (int g = 0; g < mjNGROUP; ++g) groups[g] = g == kRobotGeomGroup ? 0 : 1;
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
    double range = mj_ray(&model, &data, p_WL, direction, groups, 1, -1, &geom);
    if (config_.noise_stddev > 0.0 && range >= 0.0) range += noise(rng);
    const bool hit = range >= config_.range_min && range <= config_.range_max;
    out.ranges[i] = hit ? static_cast<float>(range) : std::numeric_limits<float>::infinity();
  }
}

}  // namespace bodyfollow::sim
