#pragma once
// Shoulder, elbow and wrist marker positions from the joint positions, by forward kinematics.
//
// The snapshot carries marker positions rather than joint values, so the renderer needs no
// robot model; whoever fills the snapshot (the control loop, a replay, the example states)
// calls ArmMarkerKinematics, which is allocation-free after construction.
#include <array>

#include "bodyfollow/gui/display_snapshot.hpp"
#include "bodyfollow/kinematics/named_chains.hpp"

namespace bodyfollow::gui {

// Arm joint values arm_<side>_1_joint .. arm_<side>_7_joint (rad).
using ArmJoints = std::array<double, 7>;

class ArmMarkerKinematics {
 public:
  // Uses the named chains left_body / right_body (base_footprint -> grasping frame, torso
  // lift first). Throws std::invalid_argument when the model lacks them.
  explicit ArmMarkerKinematics(const kinematics::RobotModel& model);

  // Markers of one arm in base_footprint: shoulder at arm_1_joint, elbow at arm_4_joint,
  // wrist at arm_6_joint. torso_lift in m.
  [[nodiscard]] ArmMarkers markers(Side side, double torso_lift, const ArmJoints& q) const;
  // The grasping frame's origin in base_footprint (the end effector of eqs. 4-5).
  [[nodiscard]] Point3 end_effector(Side side, double torso_lift, const ArmJoints& q) const;

  // z of torso_lift_link in base_footprint for a torso_lift_joint value (TorsoDisplay).
  [[nodiscard]] double torso_top_z(double torso_lift) const { return torso_z0_ + torso_lift; }
  [[nodiscard]] double torso_lift_lower() const { return torso_lower_; }
  [[nodiscard]] double torso_lift_upper() const { return torso_upper_; }

 private:
  std::array<kinematics::Chain, 2> chains_;
  double torso_z0_ = 0.0;
  double torso_lower_ = 0.0;
  double torso_upper_ = 0.0;
};

}  // namespace bodyfollow::gui
