#pragma once
// What the safety layer knows of the world in one tick, assembled at the edge: the base pose,
// the scene's furniture and fast region, laser points, and forward-kinematics results. Plain
// values and views (std::span) of buffers the edge owns, so a tick copies nothing large and
// allocates nothing. World frame W = odom (the scene description's frame); B = base_footprint.
#include <array>
#include <limits>
#include <span>

#include "bodyfollow/core/geometry.hpp"
#include "bodyfollow/core/robot_port.hpp"

namespace bodyfollow::core {

struct PlanarPoint {
  double x = 0.0;  // m
  double y = 0.0;  // m
  friend bool operator==(const PlanarPoint&, const PlanarPoint&) = default;
};

// Pose of base_footprint in W (planar).
struct PlanarPose {
  double x = 0.0;    // m
  double y = 0.0;    // m
  double yaw = 0.0;  // rad
  friend bool operator==(const PlanarPose&, const PlanarPose&) = default;
};

// A furniture piece as an axis-aligned box in W: footprint center ± size/2, from bottom to
// top (m). An open-topped container (bin, basket) has walls of `wall` thickness: an end
// effector over its interior may go down into it.
struct SafetyBox {
  PlanarPoint center;
  PlanarPoint size;
  double bottom = 0.0;
  double top = 0.0;
  bool open_top = false;
  double wall = 0.02;
  friend bool operator==(const SafetyBox&, const SafetyBox&) = default;
};

// Axis-aligned rectangle in W (the scene's open centre: fast base mode inside).
struct SafetyRegion {
  PlanarPoint min;
  PlanarPoint max;
  friend bool operator==(const SafetyRegion&, const SafetyRegion&) = default;
};

inline constexpr std::size_t kMaxHandPoints = 4;

// Per arm, from forward kinematics at the measured joints (positions in B).
struct ArmWorld {
  Vec3 p_B_elbow;  // arm_{side}_4_link origin
  Vec3 p_B_EE;     // the end-effector frame the IK solves for
  // Condition number of the arm Jacobian at the measured joints. Unknown (NaN, the
  // default) halts the arm: a loop that forgets to fill it fails safe.
  double condition = std::numeric_limits<double>::quiet_NaN();
  // (After `condition`, so the aggregate initialisations {elbow, EE, condition} keep
  // their meaning.) Outer points of the hand (the fingertips' corners) when the loop knows the
  // hand's shape: the end-effector rules guard them as well as p_B_EE, because a hand pointing down
  // reaches 0.10 m below its grasp frame and guarding the frame alone lets the fingers into a
  // table. The first hand_point_count are used; with none only p_B_EE is guarded.
  std::array<Vec3, kMaxHandPoints> p_B_hand{};
  std::size_t hand_point_count = 0;
};

struct SafetyWorld {
  PlanarPose X_W_B;
  std::span<const SafetyBox> furniture;
  bool has_fast_region = false;
  SafetyRegion fast_region;
  // Laser returns in B (both scanners merged). Non-finite points (no return) are ignored.
  std::span<const PlanarPoint> laser_points_B;
  std::array<ArmWorld, kSideCount> arms;  // indexed by Side
  PortJointArray joint_positions{};       // measured, kPortJointNames order
};

// When operator input arrived, on a monotonic clock (steady_clock, any origin, seconds).
// The wall clock is never used, so a wall-clock step cannot trip or blind the watchdog.
struct InputTiming {
  bool received = false;      // false until the first operator input has arrived
  double last_arrival = 0.0;  // s, monotonic
  double now = 0.0;           // s, monotonic, this tick
};

// Stage 3's input: the IK's joint targets and, per arm, the condition number at them.
struct JointProposal {
  JointTargets targets;  // kPortJointNames order
  // Condition number of the arm Jacobian at the proposed arm joints; NaN when unknown (then
  // the step is not taken to leave a singularity).
  std::array<double, kSideCount> condition_at_target{std::numeric_limits<double>::quiet_NaN(),
                                                     std::numeric_limits<double>::quiet_NaN()};
  // Per arm: the targets follow a joint-space path (the menu button's homing), not an IK
  // solution. The singularity share guards against the IK's joint speeds growing without
  // bound near a singularity; a joint-space path's speeds are its own (bounded by the velocity
  // limit here), so the share does not apply. Without this a homing path through a
  // near-singular posture halted there until the home timeout.
  std::array<bool, kSideCount> joint_space_move{};
  double dt = 0.01;  // s since the previous stage-3 call (the control period)
};

}  // namespace bodyfollow::core
