#pragma once
// A planar scanning laser cast with mj_ray in the scan plane of a laser link (x forward along
// the scan centre, angles counter-clockwise about the link's z, as sensor_msgs/LaserScan).
// The robot's own geometry (geom group kRobotGeomGroup) is invisible to it.
#include <random>
#include <string_view>

#include <mujoco/mujoco.h>

#include "bodyfollow/core/robot_port.hpp"
#include "bodyfollow/sim/sim_config.hpp"

namespace bodyfollow::sim {

class BaseLaser {
 public:
  // Throws std::invalid_argument if the model has no body `link`.
  BaseLaser(const mjModel& model, std::string_view link, const LaserConfig& config);

  // Fills `out` (sized on the first call, then reused: no allocation afterwards).
  void scan(const mjModel& model, const mjData& data, double stamp, std::mt19937_64& rng,
            core::LaserScan& out) const;

  [[nodiscard]] int body() const { return body_; }

 private:
  int body_ = -1;
  LaserConfig config_;
};

}  // namespace bodyfollow::sim
