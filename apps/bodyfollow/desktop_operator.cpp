#include "desktop_operator.hpp"

#include <cmath>
#include <cstdio>

namespace bodyfollow::app {

DesktopOperator::DesktopOperator(const kinematics::RobotModel& model, double frames_per_second)
    : builder_(model), frame_period_(1.0 / frames_per_second) {}

bool DesktopOperator::read(double dt, core::OperatorInput& input) {
  gui::DesktopKeys keys;
  const bool keep_running = window_.poll(keys);
  input = input_.step(keys, dt);
  return keep_running;
}

void DesktopOperator::show(const session::SessionTick& tick, core::RobotPort& robot,
                           const core::ControllerConfig& config, double elapsed) {
  if (!have_start_) {
    for (core::Side side : core::kSides) {
      p_B_EE_start_[core::index(side)] = tick.robot.arms[core::index(side)].X_B_EE.p;
    }
    have_start_ = true;
  }
  if (tick.t < next_frame_) return;
  next_frame_ = tick.t + frame_period_;
  sensors_.read_into(robot, builder_, snapshot_);
  builder_.fill(tick.robot, tick.step, tick.perception, config, snapshot_);
  snapshot_.task_elapsed_s = elapsed;
  ++snapshot_.sequence;
  window_.show(renderer_.render(snapshot_));
}

void DesktopOperator::print_summary(const core::RobotState& robot) const {
  for (core::Side side : core::kSides) {
    const core::Vec3& a = p_B_EE_start_[core::index(side)];
    const core::Vec3& b = robot.arms[core::index(side)].X_B_EE.p;
    std::printf("%s end effector in base: (%.3f, %.3f, %.3f) -> (%.3f, %.3f, %.3f), moved %.3f m\n",
                side == core::Side::left ? "left" : "right", a.x, a.y, a.z, b.x, b.y, b.z,
                std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y) +
                          (b.z - a.z) * (b.z - a.z)));
  }
}

}  // namespace bodyfollow::app
