#pragma once
// The robot's kinematic tree, loaded from URDF (urdfdom), with named serial chains.
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "bodyfollow/kinematics/chain.hpp"
#include "bodyfollow/kinematics/types.hpp"

namespace bodyfollow::kinematics {

struct JointInfo {
  std::string name;
  JointType type = JointType::fixed;
  std::string parent_link;
  std::string child_link;
  Pose X_PJ = Pose::Identity();  // joint frame in the parent link frame (URDF <origin>)
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // in the joint frame, unit length
  JointLimits limits;  // meaningful for revolute and prismatic joints
};

struct LinkInfo {
  std::string name;
  int parent_joint = -1;  // index into joints(), -1 for the root
  double mass = 0.0;      // kg (0 when the URDF has no <inertial>)
};

class RobotModel {
 public:
  // Throws std::runtime_error naming the file and what is wrong (parse error, no root, ...).
  [[nodiscard]] static RobotModel from_urdf_file(const std::filesystem::path& path);
  [[nodiscard]] static RobotModel from_urdf_string(std::string_view xml,
                                                   std::string_view source_name = "<string>");

  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] const std::string& root_link() const { return links_.front().name; }
  [[nodiscard]] std::span<const JointInfo> joints() const { return joints_; }
  [[nodiscard]] std::span<const LinkInfo> links() const { return links_; }
  // Movable (non-fixed) joints, in the order used by full-robot joint vectors.
  [[nodiscard]] std::span<const int> movable_joints() const { return movable_; }

  [[nodiscard]] std::optional<int> joint_index(std::string_view name) const;
  [[nodiscard]] std::optional<int> link_index(std::string_view name) const;

  // The serial chain from `root` to `tip` (root must be an ancestor of tip).
  // Throws std::invalid_argument naming the unknown link or the broken path.
  [[nodiscard]] Chain chain(std::string_view root, std::string_view tip) const;
  // Indices into joints() of every joint (fixed ones too) from `root` down to `tip`.
  [[nodiscard]] std::vector<int> path(std::string_view root, std::string_view tip) const;

 private:
  std::string name_;
  std::vector<JointInfo> joints_;
  std::vector<LinkInfo> links_;  // links_[0] is the root
  std::vector<int> movable_;
};

}  // namespace bodyfollow::kinematics
