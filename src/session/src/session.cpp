#include "bodyfollow/session/session.hpp"

#include <algorithm>
#include <cmath>

namespace bodyfollow::session {

Session::Session(const config::AppConfig& config, const kinematics::RobotModel& model,
                 core::RobotPort& port)
    : port_(port),
      period_(1.0 / config.robot.control_rate),
      controller_(config.controller),
      safety_(config.safety),
      reader_(model),
      ik_{ArmIk(model, core::Side::left, config.ik), ArmIk(model, core::Side::right, config.ik)},
      arm_velocity_(config.safety.joints.arm_velocity),
      home_speed_(config.controller.arms.home_speed) {}

const core::RobotState& Session::observe() {
  port_.read_joint_states(joints_);
  port_.read_odometry(odometry_);
  reader_.read(joints_, odometry_, observed_);
  observed_since_advance_ = true;
  return observed_;
}

void Session::update_arm_targets(const core::Commands& commands, double dt) {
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
      // One synchronised joint-space move, as PAL's play_motion interpolates its home motion:
      // every joint along the straight line to home, the one that needs longest at
      // arms.home_speed of its velocity limit. Sent home in one step, each joint went as fast
      // as its servo could and the early ones swung the hand off that line (0.12 m forward,
      // into a bottle just placed on a shelf).
      double fraction = 1.0;
      for (std::size_t i = 0; i < core::kArmJointCount; ++i) {
        const double remaining = std::abs(arm.q_home[i] - target[i]);
        const double step = home_speed_ * arm_velocity_[i] * dt;
        if (remaining > step) fraction = std::min(fraction, step / remaining);
      }
      for (std::size_t i = 0; i < core::kArmJointCount; ++i) {
        target[i] += fraction * (arm.q_home[i] - target[i]);
      }
    }
    was_active_[s] = active;
  }
}

void Session::begin_tick(const core::OperatorInput& input) {
  // The operator side usually observes the robot before it builds this tick's input; the port
  // reports the same robot until the next advance, so that reading (and its FK) is reused.
  if (!observed_since_advance_) (void)observe();
  if (!targets_initialised_) {
    for (const core::Side side : core::kSides) {
      arm_targets_.q[core::index(side)] = observed_.arms[core::index(side)].q;
    }
    targets_initialised_ = true;
  }
  last_.t = port_.time();
  last_.input = input;
  last_.robot = observed_;
}

void Session::send_and_advance() {
  port_.send_joint_targets(last_.sent.joints);
  port_.send_base_twist(last_.sent.twist);
  port_.send_gripper_targets(last_.sent.grippers);
  port_.advance(period_);
  observed_since_advance_ = false;
}

const SessionTick& Session::tick(const core::OperatorInput& input,
                                 const core::Perception& perception) {
  begin_tick(input);
  last_.perception = perception;
  last_.step = controller_.step(input, observed_, perception, last_.t);
  last_.safety_applied = false;
  last_.commands = last_.step.commands;
  update_arm_targets(last_.commands, period_);
  build_port_commands(last_.commands, arm_targets_, joints_, last_.sent);
  send_and_advance();
  return last_;
}

const SessionTick& Session::tick(const core::OperatorInput& input, const core::SafetyWorld& world,
                                 const core::InputTiming& timing) {
  begin_tick(input);
  last_.safety_applied = true;
  core::SafetyReport& report = last_.safety;
  const core::GateResult gated = safety_.gate(world, input, timing, report);
  // The tick records what the controller was stepped with, so a recorded session replays
  // through the controller bit for bit (eval::fill_tick_record).
  last_.input = gated.input;
  last_.perception = gated.perception;
  last_.step = controller_.step(gated.input, observed_, gated.perception, last_.t);
  last_.commands = safety_.filter(world, last_.step.commands, report);
  // Paused arms (elbow alert, watchdog) are not solved: their targets stay as last sent.
  update_arm_targets(last_.commands, period_);
  build_port_commands(last_.commands, arm_targets_, joints_, last_.sent);

  core::JointProposal proposal;
  proposal.targets = last_.sent.joints;
  proposal.dt = period_;
  for (const core::Side side : core::kSides) {
    const std::size_t s = core::index(side);
    proposal.condition_at_target[s] = ik_[s].condition(arm_targets_.q[s]);
    proposal.joint_space_move[s] =
        last_.commands.targets_valid && last_.commands.arms[s].mode == core::ArmMode::homing;
  }
  const core::LimitResult limited = safety_.limit(world, proposal, report);
  if (limited.valid) {
    last_.sent.joints = limited.targets;
  } else {
    last_.sent.joints.position = joints_.position;  // nothing valid to send: hold as measured
  }
  // The next IK step starts from what was sent, not from the unlimited solution.
  for (const core::Side side : core::kSides) {
    const std::size_t first = arm_first_joint(side);
    core::ArmJoints& q = arm_targets_.q[core::index(side)];
    for (std::size_t i = 0; i < core::kArmJointCount; ++i)
      q[i] = last_.sent.joints.position[first + i];
  }
  send_and_advance();
  return last_;
}

}  // namespace bodyfollow::session
