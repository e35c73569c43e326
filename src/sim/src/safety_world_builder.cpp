#include "bodyfollow/sim/safety_world_builder.hpp"

#include <cmath>
#include <limits>

#include "bodyfollow/core/eigen_conversions.hpp"
#include "bodyfollow/core/robot_state.hpp"
#include "bodyfollow/kinematics/named_chains.hpp"

namespace bodyfollow::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The fingertips' centre lies this far along the grasping frame's x axis (the gripper's
// approach direction): in the URDF the finger boxes (0.11 m long, centred 0.165 m below
// gripper_<side>_link) end 0.22 m below it, the grasping frame is 0.12 m below it.
constexpr double kFingertipReach = 0.10;
// Half the finger boxes' 0.05 m width (along the grasping frame's z), and the fingers' outer
// faces at their widest (0.045 m joint travel + half the 0.01 m box, along its y).
constexpr double kFingerHalfWidth = 0.025;
constexpr double kFingerOpening = 0.05;

[[nodiscard]] std::size_t arm_first(core::Side side) {
  return side == core::Side::left ? core::port_joint::arm_left_first
                                  : core::port_joint::arm_right_first;
}

// The fixed pose of a laser link in base_footprint (a chain without movable joints). The
// mounts are rolled by π (scanner upside down) and yawed ±3π/4 / ∓π/4, so the scan plane's
// angles run clockwise seen from above: the chain's rotation carries that.
[[nodiscard]] kinematics::Pose laser_mount(const kinematics::RobotModel& model, const char* link) {
  const kinematics::Chain chain = model.chain("base_footprint", link);
  kinematics::Pose X_B_L;
  chain.forward(kinematics::JointVector(0), X_B_L);
  return X_B_L;
}

}  // namespace

core::SafetyBox to_safety_box(const FurnitureBox& box) {
  core::SafetyBox out;
  out.center = {box.center[0], box.center[1]};
  out.size = {box.size[0], box.size[1]};
  out.bottom = box.bottom;
  out.top = box.top;
  out.open_top = box.kind == FurnitureKind::container;
  out.wall = box.wall;
  return out;
}

SafetyWorldBuilder::SafetyWorldBuilder(const SceneDescription& scene,
                                       const kinematics::RobotModel& model, core::RobotPort& port)
    : port_(port),
      elbow_chains_{model.chain("base_footprint", "arm_left_4_link"),
                    model.chain("base_footprint", "arm_right_4_link")},
      body_chains_{kinematics::named_chain(model, "left_body"),
                   kinematics::named_chain(model, "right_body")},
      arm_chains_{kinematics::named_chain(model, "left_grasp"),
                  kinematics::named_chain(model, "right_grasp")},
      X_B_L_{laser_mount(model, "base_front_laser_link"),
             laser_mount(model, "base_rear_laser_link")} {
  boxes_.reserve(scene.furniture.size());
  for (const FurnitureBox& box : scene.furniture) boxes_.push_back(to_safety_box(box));
  if (const auto& fast = scene.fast_region) {
    set_fast_region(
        {{fast->center[0] - 0.5 * fast->size[0], fast->center[1] - 0.5 * fast->size[1]},
         {fast->center[0] + 0.5 * fast->size[0], fast->center[1] + 0.5 * fast->size[1]}});
  }
  // Size the scans and the merged point buffer once.
  std::size_t total = 0;
  for (std::size_t l = 0; l < scans_.size(); ++l) {
    (void)port_.read_laser(static_cast<core::LaserId>(l), scans_[l]);
    offset_[l] = total;
    total += scans_[l].ranges.size();
  }
  points_.assign(total, {kNaN, kNaN});
  world_.furniture = boxes_;
  world_.laser_points_B = points_;
  (void)update();
}

void SafetyWorldBuilder::set_fast_region(const core::SafetyRegion& region) {
  world_.has_fast_region = true;
  world_.fast_region = region;
}

void SafetyWorldBuilder::fill_laser(std::size_t laser, core::PortStatus status) {
  const std::size_t first = offset_[laser];
  const std::size_t end = laser + 1 < offset_.size() ? offset_[laser + 1] : points_.size();
  if (status == core::PortStatus::stale) return;
  const core::LaserScan& scan = scans_[laser];
  const kinematics::Pose& X_B_L = X_B_L_[laser];
  for (std::size_t i = first; i < end; ++i) {
    const std::size_t ray = i - first;
    const double range =
        status == core::PortStatus::ok && ray < scan.ranges.size() ? scan.ranges[ray] : kNaN;
    if (!std::isfinite(range)) {
      points_[i] = {kNaN, kNaN};
      continue;
    }
    const double angle = scan.angle_min + static_cast<double>(ray) * scan.angle_increment;
    const Eigen::Vector3d p_B =
        X_B_L * Eigen::Vector3d(range * std::cos(angle), range * std::sin(angle), 0.0);
    points_[i] = {p_B.x(), p_B.y()};
  }
}

void SafetyWorldBuilder::fill_arms() {
  const double torso = joints_.position[core::port_joint::torso];
  for (const core::Side side : core::kSides) {
    const std::size_t s = core::index(side);
    const std::size_t first = arm_first(side);
    kinematics::JointVector q_body(static_cast<int>(core::kArmJointCount) + 1);
    q_body[0] = torso;
    for (std::size_t i = 0; i < core::kArmJointCount; ++i) {
      q_body[static_cast<int>(i) + 1] = joints_.position[first + i];
    }
    core::ArmWorld& arm = world_.arms[s];
    kinematics::Pose X;
    body_chains_[s].forward(q_body, X);
    arm.p_B_EE = core::to_vec3(X.translation());
    // The fingertips' four outer corners: along the approach axis (x), across the fingers'
    // width (z) and along the opening (y), at the fingers' widest opening.
    const Eigen::Vector3d tip = X.translation() + kFingertipReach * X.linear().col(0);
    std::size_t k = 0;
    for (const double sy : {-1.0, 1.0}) {
      for (const double sz : {-1.0, 1.0}) {
        arm.p_B_hand[k++] = core::to_vec3(tip + sy * kFingerOpening * X.linear().col(1) +
                                          sz * kFingerHalfWidth * X.linear().col(2));
      }
    }
    arm.hand_point_count = k;
    elbow_chains_[s].forward(q_body.head(elbow_chains_[s].dof()), X);
    arm.p_B_elbow = core::to_vec3(X.translation());
    kinematics::Jacobian J;
    arm_chains_[s].forward_and_jacobian(q_body.tail(static_cast<int>(core::kArmJointCount)), X, J);
    arm.condition = kinematics::manipulability(J).condition;
  }
}

const core::SafetyWorld& SafetyWorldBuilder::update() {
  port_.read_joint_states(joints_);
  port_.read_odometry(odometry_);
  world_.X_W_B = {odometry_.x, odometry_.y, odometry_.yaw};
  world_.joint_positions = joints_.position;
  for (std::size_t l = 0; l < scans_.size(); ++l) {
    fill_laser(l, port_.read_laser(static_cast<core::LaserId>(l), scans_[l]));
  }
  fill_arms();
  return world_;
}

}  // namespace bodyfollow::sim
