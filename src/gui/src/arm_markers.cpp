#include "bodyfollow/gui/arm_markers.hpp"

#include <stdexcept>

namespace bodyfollow::gui {
namespace {

// Joint-frame indices in the 8-DoF body chain: 0 torso lift, 1..7 arm joints 1..7.
constexpr int kShoulderFrame = 1;
constexpr int kElbowFrame = 4;
constexpr int kWristFrame = 6;

Point3 to_point(const kinematics::Pose& X) {
  const auto& p = X.translation();
  return {p.x(), p.y(), p.z()};
}

}  // namespace

ArmMarkerKinematics::ArmMarkerKinematics(const kinematics::RobotModel& model)
    : chains_{kinematics::named_chain(model, "left_body"),
              kinematics::named_chain(model, "right_body")} {
  for (const auto& chain : chains_) {
    if (chain.dof() != 8) {
      throw std::invalid_argument("arm marker chain " + chain.root() + " -> " + chain.tip() +
                                  ": expected 8 joints (torso lift + 7 arm), got " +
                                  std::to_string(chain.dof()));
    }
  }
  const kinematics::Chain torso = model.chain("base_footprint", "torso_lift_link");
  kinematics::Pose X;
  kinematics::JointVector zero = kinematics::JointVector::Zero(torso.dof());
  torso.forward(zero, X);
  torso_z0_ = X.translation().z();
  torso_lower_ = chains_[0].limits()[0].lower;
  torso_upper_ = chains_[0].limits()[0].upper;
}

namespace {
kinematics::JointVector body_joints(double torso_lift, const ArmJoints& q) {
  kinematics::JointVector joints(8);
  joints[0] = torso_lift;
  for (int i = 0; i < 7; ++i) joints[i + 1] = q[static_cast<std::size_t>(i)];
  return joints;
}
}  // namespace

Point3 ArmMarkerKinematics::end_effector(Side side, double torso_lift, const ArmJoints& q) const {
  kinematics::Pose X_BE;
  chains_[static_cast<std::size_t>(side)].forward(body_joints(torso_lift, q), X_BE);
  return to_point(X_BE);
}

ArmMarkers ArmMarkerKinematics::markers(Side side, double torso_lift, const ArmJoints& q) const {
  const kinematics::Chain& chain = chains_[static_cast<std::size_t>(side)];
  const kinematics::JointVector joints = body_joints(torso_lift, q);
  std::array<kinematics::Pose, kinematics::kMaxChainDof + 1> X_BJ;
  chain.forward_all(joints, X_BJ);
  return {to_point(X_BJ[kShoulderFrame]), to_point(X_BJ[kElbowFrame]), to_point(X_BJ[kWristFrame])};
}

}  // namespace bodyfollow::gui
