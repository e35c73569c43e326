#pragma once
// What the robot reports in one tick (transport-neutral plain values), measured at the edge.
//
// The core links no kinematics, so the robot adapter also hands over each arm's current
// end-effector pose X_B_EE, computed by forward kinematics from the measured joints. B is
// base_footprint; EE is the end-effector frame the IK module solves for (the grasp frame).
#include <array>
#include <cstddef>

#include "bodyfollow/core/geometry.hpp"

namespace bodyfollow::core {

inline constexpr std::size_t kArmJointCount = 7;
inline constexpr std::size_t kFingerCount = 2;
using ArmJoints = std::array<double, kArmJointCount>;  // arm_{side}_1..7_joint, rad

struct ArmMeasurement {
  ArmJoints q{};                               // rad
  std::array<double, kFingerCount> fingers{};  // gripper_{side}_{right,left}_finger_joint, m
  Pose X_B_EE;                                 // end effector in base_footprint (FK at the edge)
  friend bool operator==(const ArmMeasurement&, const ArmMeasurement&) = default;
};

// Base odometry: pose of base_footprint in odom and its twist expressed in base_footprint.
struct BaseOdometry {
  double x = 0.0;    // m
  double y = 0.0;    // m
  double yaw = 0.0;  // rad
  double vx = 0.0;   // m/s
  double vy = 0.0;   // m/s
  double wz = 0.0;   // rad/s
  friend bool operator==(const BaseOdometry&, const BaseOdometry&) = default;
};

struct RobotState {
  double torso = 0.0;                           // torso_lift_joint, m
  double head_pan = 0.0;                        // head_1_joint, rad
  double head_tilt = 0.0;                       // head_2_joint, rad (positive looks up)
  std::array<ArmMeasurement, kSideCount> arms;  // indexed by Side
  BaseOdometry odometry;
  friend bool operator==(const RobotState&, const RobotState&) = default;
};

}  // namespace bodyfollow::core
