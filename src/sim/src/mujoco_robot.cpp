#include "bodyfollow/sim/mujoco_robot.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bodyfollow/sim/coherent_sort.hpp"
#include "bodyfollow/sim/contact_prefilter.hpp"
#include "bodyfollow/sim/head_camera.hpp"
#include "bodyfollow/sim/robot_mjcf.hpp"

namespace bodyfollow::sim {
namespace {

double clamp_reported(double value, double lo, double hi, bool& clamped) {
  if (value < lo || value > hi) clamped = true;
  return std::clamp(value, lo, hi);
}

// Moves `current` towards `goal` by at most `step`.
double approach(double current, double goal, double step) {
  return current + std::clamp(goal - current, -step, step);
}

std::array<BaseLaser, 2> make_lasers(const mjModel& m, const LaserConfig& config) {
  return {BaseLaser(m, "base_front_laser_link", config),
          BaseLaser(m, "base_rear_laser_link", config)};
}

}  // namespace

MujocoRobot::MujocoRobot(const std::filesystem::path& scene_mjcf, const SimConfig& config)
    : MujocoRobot(load_model_file(scene_mjcf), config) {}

MujocoRobot::MujocoRobot(ModelPtr model, const SimConfig& config)
    : model_(std::move(model)),
      data_(make_data(*model_)),
      pair_table_(*model_),
      config_(config),
      rng_(config.seed),
      pinch_noslip_(*model_, config.pinch_noslip_iterations),
      lasers_(make_lasers(*model_, config.lasers)) {
  install_contact_prefilter();
  // Reads BODYFOLLOW_LIBC_SORT here rather than inside the first step, and, by referring to
  // it, links the broadphase's sort (coherent_sort.hpp) into every program that steps MuJoCo.
  (void)coherent_sort_enabled();
  mjModel& m = *model_;
  if (!(config.physics_timestep > 0.0)) {
    throw std::invalid_argument("SimConfig.physics_timestep must be > 0");
  }
  m.opt.timestep = config.physics_timestep;

  for (std::size_t i = 0; i < core::kPortJointCount; ++i) {
    const std::string_view name = core::kPortJointNames[i];
    const std::string key(name);
    const int j = require_id(m, mjOBJ_JOINT, name);
    const int a = require_id(m, mjOBJ_ACTUATOR, name);
    ServoJoint& joint = joints_[i];
    joint.qpos = m.jnt_qposadr[j];
    joint.dof = m.jnt_dofadr[j];
    joint.actuator = a;
    joint.lower = m.jnt_range[2 * j];
    joint.upper = m.jnt_range[2 * j + 1];
    max_force_[i] = m.actuator_forcerange[2 * a + 1];
    const int limit = require_id(m, mjOBJ_NUMERIC, std::string(kVelocityLimitPrefix) + key);
    joint.max_velocity = m.numeric_data[m.numeric_adr[limit]];
  }
  const char* base_names[3] = {kBaseJointX, kBaseJointY, kBaseJointYaw};
  for (std::size_t k = 0; k < 3; ++k) {
    const int j = require_id(m, mjOBJ_JOINT, base_names[k]);
    base_qpos_[k] = m.jnt_qposadr[j];
    base_dof_[k] = m.jnt_dofadr[j];
    base_actuator_[k] = require_id(m, mjOBJ_ACTUATOR, base_names[k]);
  }

  mj_resetData(&m, data_.get());
  for (std::size_t i = 0; i < core::kPortJointCount; ++i) {
    const double q = std::clamp(config.initial_joints[i], joints_[i].lower, joints_[i].upper);
    data_->qpos[joints_[i].qpos] = q;
    target_[i] = setpoint_[i] = q;
    data_->ctrl[joints_[i].actuator] = q;
  }
  for (std::size_t k = 0; k < 3; ++k) data_->qpos[base_qpos_[k]] = config.initial_base[k];
  mj_forward(&m, data_.get());
  next_scan_time_ = 0.0;
  cast_lasers();
}

MujocoRobot::~MujocoRobot() = default;

void MujocoRobot::read_joint_states(core::JointStates& out) const {
  out.stamp = data_->time;
  for (std::size_t i = 0; i < core::kPortJointCount; ++i) {
    out.position[i] = data_->qpos[joints_[i].qpos];
    out.velocity[i] = data_->qvel[joints_[i].dof];
    out.effort[i] = data_->actuator_force[joints_[i].actuator];
  }
}

void MujocoRobot::read_odometry(core::BaseOdometryState& out) const {
  const double yaw = data_->qpos[base_qpos_[2]];
  const double xd = data_->qvel[base_dof_[0]];
  const double yd = data_->qvel[base_dof_[1]];
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  out.stamp = data_->time;
  out.x = data_->qpos[base_qpos_[0]];
  out.y = data_->qpos[base_qpos_[1]];
  out.yaw = yaw;
  out.vx = c * xd + s * yd;
  out.vy = -s * xd + c * yd;
  out.wz = data_->qvel[base_dof_[2]];
}

void MujocoRobot::send_base_twist(const core::BaseTwistCommand& command) {
  const BaseLimits& l = config_.base;
  clamped_ = false;
  base_target_.vx = clamp_reported(command.vx, -l.linear_velocity, l.linear_velocity, clamped_);
  base_target_.vy = clamp_reported(command.vy, -l.linear_velocity, l.linear_velocity, clamped_);
  base_target_.wz = clamp_reported(command.wz, -l.angular_velocity, l.angular_velocity, clamped_);
  base_command_time_ = data_->time;
}

void MujocoRobot::send_joint_targets(const core::JointTargets& targets) {
  clamped_ = false;
  for (std::size_t i = 0; i < core::port_joint::gripper_left_first; ++i) {
    target_[i] = clamp_reported(targets.position[i], joints_[i].lower, joints_[i].upper, clamped_);
  }
}

void MujocoRobot::send_gripper_targets(const core::GripperTargets& targets) {
  clamped_ = false;
  const core::GripperTarget* sides[2] = {&targets.left, &targets.right};
  const std::size_t firsts[2] = {core::port_joint::gripper_left_first,
                                 core::port_joint::gripper_right_first};
  for (std::size_t s = 0; s < 2; ++s) {
    for (std::size_t f = 0; f < 2; ++f) {
      const std::size_t i = firsts[s] + f;
      target_[i] =
          clamp_reported(sides[s]->finger_position, joints_[i].lower, joints_[i].upper, clamped_);
      const int a = joints_[i].actuator;
      const double limit = model_->actuator_forcerange[2 * a + 1];
      max_force_[i] = clamp_reported(sides[s]->max_force, 0.0, limit, clamped_);
    }
  }
}

void MujocoRobot::update_base_control(double dt) {
  const BaseLimits& l = config_.base;
  const bool timed_out = data_->time - base_command_time_ > l.command_timeout;
  const core::BaseTwistCommand goal = timed_out ? core::BaseTwistCommand{} : base_target_;
  base_twist_.vx = approach(base_twist_.vx, goal.vx, l.linear_acceleration * dt);
  base_twist_.vy = approach(base_twist_.vy, goal.vy, l.linear_acceleration * dt);
  base_twist_.wz = approach(base_twist_.wz, goal.wz, l.angular_acceleration * dt);
  // The planar joints move along odom axes: express the twist there.
  const double yaw = data_->qpos[base_qpos_[2]];
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  data_->ctrl[base_actuator_[0]] = c * base_twist_.vx - s * base_twist_.vy;
  data_->ctrl[base_actuator_[1]] = s * base_twist_.vx + c * base_twist_.vy;
  data_->ctrl[base_actuator_[2]] = base_twist_.wz;
}

void MujocoRobot::step_once() {
  const double dt = model_->opt.timestep;
  update_base_control(dt);
  for (std::size_t i = 0; i < core::kPortJointCount; ++i) {
    const ServoJoint& joint = joints_[i];
    setpoint_[i] = approach(setpoint_[i], target_[i], joint.max_velocity * dt);
    data_->ctrl[joint.actuator] = setpoint_[i];
    // Gravity and Coriolis compensation of the servoed joints (from the last step's state).
    data_->qfrc_applied[joint.dof] = data_->qfrc_bias[joint.dof];
    model_->actuator_forcerange[2 * joint.actuator] = -max_force_[i];
    model_->actuator_forcerange[2 * joint.actuator + 1] = max_force_[i];
  }
  mj_step(model_.get(), data_.get());
  pinch_noslip_.update(*model_, *data_);
}

void MujocoRobot::advance(double dt) {
  const double step = model_->opt.timestep;
  const ScopedContactPairTable pairs(pair_table_);
  pending_time_ += dt;
  // Whole physics steps only; a remainder below half a step waits for the next call.
  while (pending_time_ > 0.5 * step) {
    step_once();
    pending_time_ -= step;
    if (config_.lasers.enabled && data_->time + 0.5 * step >= next_scan_time_) cast_lasers();
  }
}

void MujocoRobot::cast_lasers() {
  if (!config_.lasers.enabled) return;
  for (std::size_t k = 0; k < lasers_.size(); ++k) {
    lasers_[k].scan(*model_, *data_, data_->time, rng_, scans_[k]);
    scan_fresh_[k] = true;
  }
  next_scan_time_ = data_->time + 1.0 / config_.lasers.rate;
}

core::PortStatus MujocoRobot::read_laser(core::LaserId id, core::LaserScan& out) {
  if (!config_.lasers.enabled) return core::PortStatus::unavailable;
  const auto k = static_cast<std::size_t>(id);
  const core::LaserScan& scan = scans_[k];
  out.stamp = scan.stamp;
  out.angle_min = scan.angle_min;
  out.angle_increment = scan.angle_increment;
  out.range_min = scan.range_min;
  out.range_max = scan.range_max;
  out.ranges.resize(scan.ranges.size());
  std::copy(scan.ranges.begin(), scan.ranges.end(), out.ranges.begin());
  const bool fresh = scan_fresh_[k];
  scan_fresh_[k] = false;
  return fresh ? core::PortStatus::ok : core::PortStatus::stale;
}

core::PortStatus MujocoRobot::read_head_camera(core::RgbImage& out) {
  if (!camera_tried_) {
    camera_tried_ = true;
    try {
      camera_ = std::make_unique<HeadCamera>(*model_);
    } catch (const std::exception& e) {
      camera_error_ = e.what();
    }
  }
  if (!camera_) return core::PortStatus::unavailable;
  camera_->render(*model_, *data_, out);
  return core::PortStatus::ok;
}

std::string MujocoRobot::camera_backend() const {
  return camera_ ? std::string(camera_->backend_name()) : std::string();
}

}  // namespace bodyfollow::sim
