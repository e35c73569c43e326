#pragma once
// The safety layer's world summary (core::SafetyWorld) for a robot in a study scene: the
// scene's furniture converted once into SafetyBoxes, and per tick the base pose (odom = the
// scene's world frame), both lasers' returns in base_footprint, and per arm the elbow
// (arm_<side>_4_link origin) and end-effector (grasping frame) positions, the fingertips'
// four outer corners (the hand points the end-effector rules also guard) and the arm
// Jacobian's condition number by forward kinematics at the measured joints.
//
// The fast region is the scene's (`fast_region`; the shipped scenes have none, see
// docs/simulation.md) or one set with set_fast_region; without one the safety config's
// speed_mode.fast_without_region decides (default slow).
// Construction allocates (it reads both lasers once to size the point buffer); update() allocates
// nothing and throws nothing.
#include <array>
#include <vector>

#include "bodyfollow/core/robot_port.hpp"
#include "bodyfollow/core/safety_world.hpp"
#include "bodyfollow/kinematics/chain.hpp"
#include "bodyfollow/kinematics/robot_model.hpp"
#include "bodyfollow/sim/scene_description.hpp"

namespace bodyfollow::sim {

// A furniture piece of the scene description as the safety layer's box.
[[nodiscard]] core::SafetyBox to_safety_box(const FurnitureBox& box);

class SafetyWorldBuilder {
 public:
  // Throws std::invalid_argument if the model lacks a needed link.
  SafetyWorldBuilder(const SceneDescription& scene, const kinematics::RobotModel& model,
                     core::RobotPort& port);

  void set_fast_region(const core::SafetyRegion& region);

  // Reads the port's joints, odometry and lasers and refills the world. A laser that has no
  // new scan keeps its previous points; an unavailable one contributes no returns.
  const core::SafetyWorld& update();

  [[nodiscard]] const core::SafetyWorld& world() const { return world_; }
  [[nodiscard]] std::span<const core::SafetyBox> boxes() const { return boxes_; }

 private:
  void fill_laser(std::size_t laser, core::PortStatus status);
  void fill_arms();

  core::RobotPort& port_;
  std::vector<core::SafetyBox> boxes_;
  std::array<kinematics::Chain, core::kSideCount> elbow_chains_;  // base_footprint -> arm_4
  std::array<kinematics::Chain, core::kSideCount> body_chains_;   // base_footprint -> grasp
  std::array<kinematics::Chain, core::kSideCount> arm_chains_;    // torso_lift_link -> grasp
  std::array<kinematics::Pose, 2> X_B_L_;  // laser links in base_footprint (front, rear)
  std::array<core::LaserScan, 2> scans_;
  std::array<std::size_t, 2> offset_{};  // first point of each laser in points_
  std::vector<core::PlanarPoint> points_;
  core::JointStates joints_;
  core::BaseOdometryState odometry_;
  core::SafetyWorld world_;
};

}  // namespace bodyfollow::sim
