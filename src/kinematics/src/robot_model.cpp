#include "bodyfollow/kinematics/robot_model.hpp"

#include <algorithm>
#include <limits>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <urdf_parser/urdf_parser.h>

namespace bodyfollow::kinematics {
namespace {

JointType to_joint_type(const urdf::Joint& joint, std::string_view source) {
  switch (joint.type) {
    case urdf::Joint::REVOLUTE: return JointType::revolute;
    case urdf::Joint::CONTINUOUS: return JointType::continuous;
    case urdf::Joint::PRISMATIC: return JointType::prismatic;
    case urdf::Joint::FIXED: return JointType::fixed;
    default:
      throw std::runtime_error(std::string(source) + ": joint '" + joint.name +
                               "' has a type this model does not support (floating or planar); "
                               "expected revolute, continuous, prismatic or fixed");
  }
}

Pose to_pose(const urdf::Pose& p) {
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  Pose X = Pose::Identity();
  X.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return X;
}

JointInfo to_joint_info(const urdf::Joint& joint, std::string_view source) {
  JointInfo info;
  info.name = joint.name;
  info.type = to_joint_type(joint, source);
  info.parent_link = joint.parent_link_name;
  info.child_link = joint.child_link_name;
  info.X_PJ = to_pose(joint.parent_to_joint_origin_transform);
  if (info.type != JointType::fixed) {
    const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
    if (axis.norm() < 1e-9) {
      throw std::runtime_error(std::string(source) + ": joint '" + joint.name +
                               "' has a zero-length axis");
    }
    info.axis = axis.normalized();
  }
  if (joint.limits) {
    info.limits = {joint.limits->lower, joint.limits->upper, joint.limits->velocity,
                   joint.limits->effort};
  }
  if (info.type == JointType::continuous) {
    // Unbounded rotation; keep the velocity and effort limits from the file.
    info.limits.lower = -std::numeric_limits<double>::infinity();
    info.limits.upper = std::numeric_limits<double>::infinity();
  }
  if ((info.type == JointType::revolute || info.type == JointType::prismatic) &&
      !(info.limits.lower <= info.limits.upper)) {
    throw std::runtime_error(std::string(source) + ": joint '" + joint.name +
                             "' has lower limit " + std::to_string(info.limits.lower) +
                             " above upper limit " + std::to_string(info.limits.upper));
  }
  return info;
}

}  // namespace

RobotModel RobotModel::from_urdf_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error("cannot open robot model '" + path.string() +
                             "' (set --urdf or BODYFOLLOW_DATA_DIR)");
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  return from_urdf_string(buffer.str(), path.string());
}

RobotModel RobotModel::from_urdf_string(std::string_view xml, std::string_view source_name) {
  const urdf::ModelInterfaceSharedPtr urdf_model = urdf::parseURDF(std::string(xml));
  if (!urdf_model) {
    throw std::runtime_error(std::string(source_name) +
                             ": not a valid URDF (urdfdom's message is printed above)");
  }
  const urdf::LinkConstSharedPtr root = urdf_model->getRoot();
  if (!root) throw std::runtime_error(std::string(source_name) + ": URDF has no root link");

  RobotModel model;
  model.name_ = urdf_model->getName();
  // Depth-first from the root, children in the file's order: parents always precede children.
  const auto visit = [&](const auto& self, const urdf::LinkConstSharedPtr& link,
                         int parent_joint) -> void {
    model.links_.push_back({link->name, parent_joint, link->inertial ? link->inertial->mass : 0.0});
    for (const urdf::JointSharedPtr& joint : link->child_joints) {
      model.joints_.push_back(to_joint_info(*joint, source_name));
      const int joint_index = static_cast<int>(model.joints_.size()) - 1;
      if (model.joints_.back().type != JointType::fixed) model.movable_.push_back(joint_index);
      urdf::LinkSharedPtr child;
      urdf_model->getLink(joint->child_link_name, child);
      self(self, child, joint_index);
    }
  };
  visit(visit, root, -1);
  return model;
}

std::optional<int> RobotModel::joint_index(std::string_view name) const {
  const auto it = std::find_if(joints_.begin(), joints_.end(),
                               [&](const JointInfo& j) { return j.name == name; });
  if (it == joints_.end()) return std::nullopt;
  return static_cast<int>(it - joints_.begin());
}

std::optional<int> RobotModel::link_index(std::string_view name) const {
  const auto it = std::find_if(links_.begin(), links_.end(),
                               [&](const LinkInfo& l) { return l.name == name; });
  if (it == links_.end()) return std::nullopt;
  return static_cast<int>(it - links_.begin());
}

std::vector<int> RobotModel::path(std::string_view root, std::string_view tip) const {
  const auto root_index = link_index(root);
  const auto tip_index = link_index(tip);
  if (!root_index) throw std::invalid_argument("chain root: no link named '" + std::string(root) + "'");
  if (!tip_index) throw std::invalid_argument("chain tip: no link named '" + std::string(tip) + "'");
  std::vector<int> joints;  // collected from the tip upwards, then reversed
  int link = *tip_index;
  while (link != *root_index) {
    const int joint = links_[static_cast<std::size_t>(link)].parent_joint;
    if (joint < 0) {
      throw std::invalid_argument("chain: link '" + std::string(root) +
                                  "' is not an ancestor of '" + std::string(tip) + "'");
    }
    joints.push_back(joint);
    link = *link_index(joints_[static_cast<std::size_t>(joint)].parent_link);
  }
  std::reverse(joints.begin(), joints.end());
  return joints;
}

Chain RobotModel::chain(std::string_view root, std::string_view tip) const {
  const std::vector<int> joints_on_path = path(root, tip);
  Chain chain;
  chain.root_ = root;
  chain.tip_ = tip;
  // Fold fixed joints into the transform that precedes the next movable joint (or the tip).
  Pose X_acc = Pose::Identity();
  for (const int j : joints_on_path) {
    const JointInfo& joint = joints_[static_cast<std::size_t>(j)];
    X_acc = X_acc * joint.X_PJ;
    if (joint.type == JointType::fixed) continue;
    if (chain.dof() == kMaxChainDof) {
      throw std::invalid_argument("chain " + std::string(root) + " -> " + std::string(tip) +
                                  " has more than " + std::to_string(kMaxChainDof) +
                                  " movable joints");
    }
    chain.segments_.push_back({X_acc.linear(), X_acc.translation(), joint.axis, joint.type});
    chain.joint_names_.push_back(joint.name);
    chain.model_joints_.push_back(j);
    chain.limits_.push_back(joint.limits);
    X_acc = Pose::Identity();
  }
  chain.R_tip_ = X_acc.linear();
  chain.p_tip_ = X_acc.translation();
  chain.classify_axes();
  return chain;
}

}  // namespace bodyfollow::kinematics
