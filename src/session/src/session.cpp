#include "bodyfollow/session/session.hpp"

namespace bodyfollow::session {

Session::Session(const config::AppConfig& config, const kinematics::RobotModel& model,
                 core::RobotPort& port)
    : port_(port),
      period_(1.0 / config.robot.control_rate),
      controller_(config.controller),
      reader_(model),
      ik_{ArmIk(model, core::Side::left, config.ik), ArmIk(model, core::Side::right, config.ik)} {}

const core::RobotState& Session::observe() {
  port_.read_joint_states(joints_);
  port_.read_odometry(odometry_);
  reader_.read(joints_, odometry_, observed_);
  return observed_;
}

void Session::update_arm_targets(double dt) {
  const core::Commands& commands = last_.step.commands;
  for (const core::Side side : core::kSides) {
    const std::size_t s = core::index(side);
    const core::ArmCommand& arm = commands.arms[s];
    ArmIkReport& report = last_.ik[s];
    report = {};
    core::ArmJoints& target = arm_targets_.q[s];
    const bool active = commands.targets_valid && arm.mode == core::ArmMode::active;
    if (active) {
      // Seeded from the previous solution while the arm stays active (the servos lag the
      // targets; seeding from the measured joints would halve the arm's speed), from the
      // measured joints when it becomes active.
      const core::ArmJoints& seed = was_active_[s] ? target : last_.robot.arms[s].q;
      const kinematics::IkResult r = ik_[s].track(arm.X_B_EE_target, last_.robot.torso, seed, dt);
      report.solved_this_tick = true;
      report.status = r.status;
      report.iterations = r.iterations;
      report.position_error = r.position_error;
      report.orientation_error = r.orientation_error;
      // Anything but a hold-status moves the arm; invalid input and a rejected jump hold it.
      if (r.status != kinematics::IkStatus::invalid_input &&
          r.status != kinematics::IkStatus::jump_rejected) {
        for (std::size_t i = 0; i < core::kArmJointCount; ++i) {
          target[i] = r.q[static_cast<int>(i)];
        }
      } else if (!was_active_[s]) {
        target = last_.robot.arms[s].q;
      }
    } else if (commands.targets_valid && arm.mode == core::ArmMode::homing) {
      target = arm.q_home;
    }
    was_active_[s] = active;
  }
}

const SessionTick& Session::tick(const core::OperatorInput& input,
                                 const core::Perception& perception) {
  (void)observe();
  if (!targets_initialised_) {
    for (const core::Side side : core::kSides) {
      arm_targets_.q[core::index(side)] = observed_.arms[core::index(side)].q;
    }
    targets_initialised_ = true;
  }
  last_.t = port_.time();
  last_.input = input;
  last_.robot = observed_;
  last_.perception = perception;
  last_.step = controller_.step(input, observed_, perception, last_.t);
  update_arm_targets(period_);
  build_port_commands(last_.step.commands, arm_targets_, joints_, last_.sent);
  port_.send_joint_targets(last_.sent.joints);
  port_.send_base_twist(last_.sent.twist);
  port_.send_gripper_targets(last_.sent.grippers);
  port_.advance(period_);
  return last_;
}

}  // namespace bodyfollow::session
