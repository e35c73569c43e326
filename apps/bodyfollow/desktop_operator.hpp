#pragma once
// `bodyfollow sim --operator desktop`: a person drives the simulated robot from a desktop
// window (gui::DesktopWindow + gui::DesktopInput) and sees the operator display live.
#include <array>

#include "bodyfollow/core/controller_config.hpp"
#include "bodyfollow/core/robot_port.hpp"
#include "bodyfollow/gui/desktop_window.hpp"
#include "bodyfollow/gui/display_renderer.hpp"
#include "bodyfollow/gui/session_snapshot.hpp"
#include "bodyfollow/session/session.hpp"

namespace bodyfollow::app {

class DesktopOperator {
 public:
  // Opens the window (throws "no X display: ..." without one). The display is redrawn at
  // most `frames_per_second` times a second of robot time.
  DesktopOperator(const kinematics::RobotModel& model, double frames_per_second);

  // Reads the window and advances the virtual devices by dt. False once the person quit.
  [[nodiscard]] bool read(double dt, core::OperatorInput& input);

  // Draws the tick (camera, lasers, state) into the window when a frame is due.
  void show(const session::SessionTick& tick, core::RobotPort& robot,
            const core::ControllerConfig& config, double elapsed);

  // Prints where the end effectors went (the Xvfb test reads this line).
  void print_summary(const core::RobotState& robot) const;

 private:
  gui::DesktopWindow window_;
  gui::DesktopInput input_;
  gui::DisplayRenderer renderer_;
  gui::SessionSnapshotBuilder builder_;
  gui::DisplaySnapshot snapshot_;
  gui::PortSensors sensors_;
  double frame_period_;
  double next_frame_ = 0.0;
  bool have_start_ = false;
  std::array<core::Vec3, core::kSideCount> p_B_EE_start_{};
};

}  // namespace bodyfollow::app
