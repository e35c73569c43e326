#pragma once
// Shared by the display tests: the robot model's marker kinematics, loaded once.
#include <string>

#include "bodyfollow/gui/arm_markers.hpp"

namespace bodyfollow::gui::testing {

inline const ArmMarkerKinematics& marker_kinematics() {
  static const kinematics::RobotModel model = kinematics::RobotModel::from_urdf_file(
      std::string(BODYFOLLOW_SOURCE_DIR) + "/models/tiago_dual_omni/tiago_dual_omni.urdf");
  static const ArmMarkerKinematics markers(model);
  return markers;
}

}  // namespace bodyfollow::gui::testing
