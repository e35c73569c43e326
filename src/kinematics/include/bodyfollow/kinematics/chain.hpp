#pragma once
// A serial kinematic chain, precomputed for fast, allocation-free FK and Jacobians.
//
// Frames: R is the chain's root link, T its tip link. Joint i's motion is about (or along) its
// axis in its own joint frame; fixed joints between movable ones are folded into the
// preceding transform at construction.
#include <array>
#include <string>
#include <vector>

#include "bodyfollow/kinematics/types.hpp"

namespace bodyfollow::kinematics {

class Chain {
 public:
  struct Segment {
    Eigen::Matrix3d R_prev;        // rotation of this joint frame in the previous joint's frame
    Eigen::Vector3d p_prev;        // origin of this joint frame in the previous joint's frame
    Eigen::Vector3d axis;          // unit axis in this joint frame
    JointType type = JointType::revolute;
    bool axis_is_z = false;        // the common case (every TIAGo arm joint): a cheaper update
  };

  Chain() = default;

  [[nodiscard]] int dof() const { return static_cast<int>(segments_.size()); }
  [[nodiscard]] const std::string& root() const { return root_; }
  [[nodiscard]] const std::string& tip() const { return tip_; }
  [[nodiscard]] const std::vector<std::string>& joint_names() const { return joint_names_; }
  // For each chain joint, its index in RobotModel::joints().
  [[nodiscard]] const std::vector<int>& model_joint_indices() const { return model_joints_; }
  [[nodiscard]] const std::vector<JointLimits>& limits() const { return limits_; }
  [[nodiscard]] const std::vector<Segment>& segments() const { return segments_; }

  // X_RT: pose of the tip in the root frame for joint values q (size dof()).
  void forward(const Eigen::Ref<const Eigen::VectorXd>& q, Pose& X_RT) const;

  // Forward kinematics and the geometric Jacobian of the tip origin, both in the root frame.
  // J rows 0–2: linear velocity of the tip origin; rows 3–5: angular velocity.
  void forward_and_jacobian(const Eigen::Ref<const Eigen::VectorXd>& q, Pose& X_RT,
                            Jacobian& J) const;

  // Pose of each joint frame (after its own motion) in the root frame, then the tip:
  // X_RJ[0..dof-1] and X_RJ[dof] = X_RT. Used for elbow/wrist markers and collision checks.
  void forward_all(const Eigen::Ref<const Eigen::VectorXd>& q,
                   std::array<Pose, kMaxChainDof + 1>& X_RJ) const;

  // Midpoint of each joint's limits (the "nominal" seed of the TRAC-IK benchmark method).
  [[nodiscard]] JointVector mid_range() const;
  [[nodiscard]] bool within_limits(const Eigen::Ref<const Eigen::VectorXd>& q,
                                   double tolerance = 0.0) const;

 private:
  friend class RobotModel;
  void classify_axes();
  std::string root_, tip_;
  std::vector<std::string> joint_names_;
  std::vector<int> model_joints_;
  std::vector<JointLimits> limits_;
  std::vector<Segment> segments_;
  // Fixed transform from the last joint frame (or the root when dof = 0) to the tip.
  Eigen::Matrix3d R_tip_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_tip_ = Eigen::Vector3d::Zero();
};

// Manipulability of a 6×n Jacobian (singular values of J): σ_min, κ = σ_max/σ_min and
// Yoshikawa's w = sqrt(det(J Jᵀ)) = product of the singular values (for n ≥ 6).
struct Manipulability {
  double sigma_min = 0.0;
  double sigma_max = 0.0;
  double condition = 0.0;  // +inf at a singularity
  double yoshikawa = 0.0;
};
[[nodiscard]] Manipulability manipulability(const Jacobian& J);

}  // namespace bodyfollow::kinematics
