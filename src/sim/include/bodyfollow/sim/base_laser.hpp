#pragma once
// A planar scanning laser cast in the scan plane of a laser link (x forward along the scan
// centre, angles counter-clockwise about the link's z, as sensor_msgs/LaserScan). The robot's
// own geometry (geom group kRobotGeomGroup) is invisible to it.
//
// Each ray gives what mj_ray would (the same geoms in the same order, the same per-geom ray
// tests, the same tie rule), but a scan first keeps only the geoms whose bounding sphere
// crosses the scan plane: mj_ray would test every geom of the scene against every one of the
// 541 rays, and most of them (the robot's, objects on tables, shelf boards above the plane)
// can never be hit by a ray in it.
#include <random>
#include <string_view>
#include <vector>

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
            core::LaserScan& out);

  // The distance along `direction` (unit, world) from `origin` to the first geom among this
  // scan's candidates, or -1 if none is hit; `geom` gets its id (-1 if none). Call after
  // select_candidates; `scan` does both.
  [[nodiscard]] double cast(const mjModel& model, const mjData& data, const mjtNum origin[3],
                            const mjtNum direction[3], int& geom) const;
  // Keeps the visible geoms whose bounding sphere reaches the scan plane at the link's pose.
  void select_candidates(const mjModel& model, const mjData& data);

  [[nodiscard]] int body() const { return body_; }

 private:
  int body_ = -1;
  LaserConfig config_;
  std::vector<int> visible_;     // geoms mj_ray would test with our group filter, model order
  std::vector<int> candidates_;  // this scan's subset of visible_ (capacity reserved)
};

}  // namespace bodyfollow::sim
