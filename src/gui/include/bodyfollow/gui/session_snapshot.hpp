#pragma once
// Fills a DisplaySnapshot from one control tick: the robot state, the controller's step
// (commands and explanation), the perception summary and the lasers. The control loop, a
// replay and the demo all draw through this, so the display shows what the step decided.
// Allocation-free after construction (the camera image is copied by the caller).
#include <array>

#include "bodyfollow/core/controller.hpp"
#include "bodyfollow/core/controller_config.hpp"
#include "bodyfollow/core/robot_port.hpp"
#include "bodyfollow/gui/arm_markers.hpp"
#include "bodyfollow/gui/display_snapshot.hpp"
#include "bodyfollow/kinematics/robot_model.hpp"

namespace bodyfollow::gui {

class SessionSnapshotBuilder {
 public:
  // Arm markers from the model's left_body / right_body chains; laser mounts from
  // base_front_laser_link and base_rear_laser_link.
  explicit SessionSnapshotBuilder(const kinematics::RobotModel& model);

  // Arms, torso, base mode and input arrows, coupling region and the indicator.
  void fill(const core::RobotState& robot, const core::StepResult& step,
            const core::Perception& perception, const core::ControllerConfig& config,
            DisplaySnapshot& out) const;

  // Replaces the mini-map's points and sectors with the two scans (ranges in each laser's
  // frame; points beyond `max_range` are left out).
  void set_lasers(const core::LaserScan& front, const core::LaserScan& rear, double max_range,
                  DisplaySnapshot& out) const;

 private:
  ArmMarkerKinematics markers_;
  std::array<kinematics::Pose, 2> X_B_laser_;  // front, rear
};

// The head-camera image and the laser mini-map of a frame, read from a robot port into
// buffers kept from frame to frame (the demo, the desktop operator and replay share it).
class PortSensors {
 public:
  void read_into(core::RobotPort& port, const SessionSnapshotBuilder& builder,
                 DisplaySnapshot& out);

 private:
  core::RgbImage camera_;
  core::LaserScan front_, rear_;
};

// The indicator's text for a step: which rule moves the body and why (empty when none).
void describe_coupling(const core::Explanation& why, CouplingIndicator& out);

}  // namespace bodyfollow::gui
