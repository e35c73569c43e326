#pragma once
// Fixed-capacity Eigen types for kinematic chains: sized at run time, stored inline, so FK,
// Jacobians and IK never touch the heap.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace bodyfollow::kinematics {

// Longest chain we support: 7 arm joints plus torso_lift_joint, with room for a spare.
inline constexpr int kMaxChainDof = 9;

using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxChainDof, 1>;
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxChainDof>;  // rows: v, ω
using Pose = Eigen::Isometry3d;

enum class JointType { revolute, continuous, prismatic, fixed };

struct JointLimits {
  double lower = 0.0;     // rad or m
  double upper = 0.0;     // rad or m
  double velocity = 0.0;  // rad/s or m/s
  double effort = 0.0;    // N·m or N
};

}  // namespace bodyfollow::kinematics
