#include "bodyfollow/session/scripted_operator.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "bodyfollow/core/eigen_conversions.hpp"

namespace bodyfollow::session {
namespace {

constexpr int kPressTicks = 3;  // a press held this many ticks, then released as long
// The camera looks this far below the headset's gaze (controller head.pitch_offset).
constexpr double kHeadPitchOffset = 0.52;
constexpr double kHomeSettle = 3.0;  // s after the menu press before the plan ends

Eigen::Vector3d horizontal_unit(const Eigen::Vector3d& v) {
  Eigen::Vector3d h(v.x(), v.y(), 0.0);
  const double n = h.norm();
  return n > 1e-9 ? Eigen::Vector3d(h / n) : Eigen::Vector3d::UnitX();
}

// World -> base_footprint with the odometry pose (odom = world in simulation).
Eigen::Vector3d to_base(const core::BaseOdometry& base, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d d(p_W.x() - base.x, p_W.y() - base.y, p_W.z());
  return Eigen::AngleAxisd(-base.yaw, Eigen::Vector3d::UnitZ()) * d;
}

// The headset orientation looking along yaw (left positive) and elevation (up positive).
core::Quat gaze(double yaw, double elevation) {
  const Eigen::Quaterniond q = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(-elevation, Eigen::Vector3d::UnitY());
  return core::to_quat(q);
}

bool holds_button(OperatorPhase phase) {
  return phase == OperatorPhase::activate || phase == OperatorPhase::close ||
         phase == OperatorPhase::open || phase == OperatorPhase::home;
}

}  // namespace

ScriptedOperator::ScriptedOperator(const ScriptedOperatorConfig& config,
                                   const core::Vec3& p_W_object_start, const core::Vec3& p_W_place)
    : config_(config) {
  p_W_grasp_ = {p_W_object_start.x, p_W_object_start.y, p_W_object_start.z + config.grasp_height};
  p_W_place_grasp_ = {p_W_place.x, p_W_place.y, p_W_place.z + config.grasp_height};
  // The hands rest in front of the operator until the grip press.
  for (core::HandController& hand : input_.hands) {
    hand.tracked = true;
    hand.X_O_C = {{0.3, 0.0, 1.0}, {}};
  }
  input_.headset.tracked = true;
}

void ScriptedOperator::enter(OperatorPhase phase, double t) {
  phase_ = phase;
  phase_started_ = t;
  press_ticks_ = 0;
  best_error_ = std::numeric_limits<double>::infinity();
  best_error_time_ = t;
  push_axis_ = -1;
}

void ScriptedOperator::watch_headway(double error, const Eigen::Vector3d& p_B_error, double t) {
  // A push ends once the body has carried the hand level with the goal on its axis.
  if (push_axis_ >= 0 && push_sign_ * p_B_error[push_axis_] <= 0.0) {
    push_axis_ = -1;
    best_error_ = error;
    best_error_time_ = t;
  }
  if (error < best_error_ - config_.stall_progress) {
    best_error_ = error;
    best_error_time_ = t;
  }
  if (push_axis_ < 0 && t - best_error_time_ > config_.stall_time) {
    Eigen::Index axis = 0;
    (void)p_B_error.cwiseAbs().maxCoeff(&axis);
    push_axis_ = static_cast<int>(axis);
    push_sign_ = p_B_error[axis] > 0.0 ? 1.0 : -1.0;
    best_error_time_ = t;
  }
}

core::Vec3 ScriptedOperator::waypoint_W(OperatorPhase phase) const {
  const Eigen::Vector3d a = core::to_eigen(approach_W_);
  const Eigen::Vector3d a_place = core::to_eigen(place_approach_W_);
  // The grasping frame stops short of the object's axis by the pads' reach.
  const Eigen::Vector3d grasp = core::to_eigen(p_W_grasp_) - config_.pad_reach * a;
  const Eigen::Vector3d place = core::to_eigen(p_W_place_grasp_) - config_.pad_reach * a_place;
  const Eigen::Vector3d up(0.0, 0.0, config_.lift_height);
  switch (phase) {
    case OperatorPhase::pre_grasp:
      return core::to_vec3(grasp - config_.approach_distance * a);
    case OperatorPhase::lift:
      return core::to_vec3(grasp + up);
    case OperatorPhase::pull_back:
      return core::to_vec3(grasp + up - config_.retreat_distance * a);
    case OperatorPhase::carry:
      return core::to_vec3(place + up - config_.retreat_distance * a_place);
    case OperatorPhase::insert:
      return core::to_vec3(place + up);
    case OperatorPhase::lower:
    case OperatorPhase::open:
      return core::to_vec3(place);
    case OperatorPhase::back_off:
      // Straight up, the open fingers sliding off the object (backing out would fold the
      // arm into the body, which it cannot reach at a low height).
      return core::to_vec3(place + Eigen::Vector3d(0.0, 0.0, config_.release_lift));
    default:
      return core::to_vec3(grasp);
  }
}

void ScriptedOperator::move_hand_toward(const core::Vec3& p_B_goal, const core::Quat& R_B_goal,
                                        double dt, const core::RobotState& robot) {
  // Past a boundary of the region the hand only reaches `push` beyond it: the body moves
  // until the goal comes inside, then the hand goes to the goal itself.
  const auto reach = [&](double goal, double lower, double upper) {
    if (goal > upper) return upper + config_.push;
    if (goal < lower) return lower - config_.push;
    return goal;
  };
  Eigen::Vector3d goal(reach(p_B_goal.x, config_.region_x_min, config_.region_x_max),
                       reach(p_B_goal.y, config_.region_y_min, config_.region_y_max),
                       reach(p_B_goal.z, config_.region_z_min, config_.region_z_max));
  if (push_axis_ >= 0) {
    const double lower[3] = {config_.region_x_min, config_.region_y_min, config_.region_z_min};
    const double upper[3] = {config_.region_x_max, config_.region_y_max, config_.region_z_max};
    const auto k = static_cast<std::size_t>(push_axis_);
    goal[push_axis_] = push_sign_ > 0.0 ? upper[k] + config_.push : lower[k] - config_.push;
  }
  // The target moves toward the goal at the hand's speed and turn rate.
  const Eigen::Vector3d p = core::to_eigen(X_B_target_.p);
  const Eigen::Vector3d step = goal - p;
  const bool fine = phase_ == OperatorPhase::grasp || phase_ == OperatorPhase::lift ||
                    phase_ == OperatorPhase::insert || phase_ == OperatorPhase::lower ||
                    phase_ == OperatorPhase::back_off;
  const double max_step = (fine ? config_.fine_speed : config_.hand_speed) * dt;
  const Eigen::Vector3d p_new =
      step.norm() > max_step ? Eigen::Vector3d(p + step.normalized() * max_step) : goal;
  const Eigen::Quaterniond q = core::to_eigen(X_B_target_.q);
  const Eigen::Quaterniond q_goal = core::to_eigen(R_B_goal);
  const double angle = q.angularDistance(q_goal);
  const double max_turn = config_.hand_turn_rate * dt;
  const Eigen::Quaterniond q_new = angle > max_turn ? q.slerp(max_turn / angle, q_goal) : q_goal;
  X_B_target_ = {core::to_vec3(p_new), core::to_quat(q_new.normalized())};

  // Invert the clutch (docs/controller.md): target = EE_latched + controller displacement,
  // riding with the torso; rotation relative to the latch.
  core::HandController& hand = input_.hands[core::index(config_.hand)];
  const Eigen::Vector3d dp = p_new - core::to_eigen(X_B_EE_latched_.p) -
                             Eigen::Vector3d(0.0, 0.0, robot.torso - torso_latched_);
  const Eigen::Quaterniond q_C =
      q_new * core::to_eigen(X_B_EE_latched_.q).conjugate() * core::to_eigen(X_O_C_latched_.q);
  hand.X_O_C = {core::to_vec3(core::to_eigen(X_O_C_latched_.p) + dp),
                core::to_quat(q_C.normalized())};
}

core::OperatorInput ScriptedOperator::act(const OperatorView& view) {
  const double t = view.t;
  const double dt = started_ ? std::max(0.0, t - last_t_) : 0.0;
  last_t_ = t;
  const core::RobotState& robot = view.robot;
  const core::BaseOdometry& base = robot.odometry;
  if (!started_) {
    started_ = true;
    phase_started_ = t;
    const Eigen::Vector3d from_base =
        core::to_eigen(p_W_grasp_) - Eigen::Vector3d(base.x, base.y, 0);
    approach_W_ = core::to_vec3(horizontal_unit(from_base));
  }
  if (phase_ != OperatorPhase::look && !finished() && t - phase_started_ > config_.phase_timeout) {
    enter(OperatorPhase::failed, t);
  }
  // Before the grasp the operator follows the object where it stands now.
  if (phase_ <= OperatorPhase::grasp) {
    p_W_grasp_ = {view.p_W_object.x, view.p_W_object.y, view.p_W_object.z + config_.grasp_height};
  }

  // Buttons: pressed for a few ticks at the start of a button phase, then released.
  core::HandController& hand = input_.hands[core::index(config_.hand)];
  hand.grip = hand.trigger = hand.menu = false;
  if (holds_button(phase_) && press_ticks_ < kPressTicks) {
    ++press_ticks_;
    hand.grip = phase_ == OperatorPhase::activate;
    hand.trigger = phase_ == OperatorPhase::close || phase_ == OperatorPhase::open;
    hand.menu = phase_ == OperatorPhase::home;
  }

  // Gaze: at the object until it is lifted, then at the place point.
  const bool carrying = phase_ >= OperatorPhase::pull_back;
  const Eigen::Vector3d p_B_look =
      to_base(base, core::to_eigen(carrying ? p_W_place_grasp_ : p_W_grasp_));
  const Eigen::Vector3d p_B_head(0.05, 0.0, 1.17 + robot.torso);
  const Eigen::Vector3d d = p_B_look - p_B_head;
  const double yaw = std::atan2(d.y(), d.x());
  const double elevation = std::atan2(d.z(), std::hypot(d.x(), d.y())) + kHeadPitchOffset;
  input_.headset.R_O_H =
      phase_ == OperatorPhase::done ? gaze(0.0, kHeadPitchOffset) : gaze(yaw, elevation);

  const core::ArmMeasurement& arm = robot.arms[core::index(config_.hand)];
  const auto approach_yaw = [&](const core::Vec3& a_W) {
    const double yaw_W = std::atan2(a_W.y, a_W.x);
    return core::to_quat(
        Eigen::Quaterniond(Eigen::AngleAxisd(yaw_W - base.yaw, Eigen::Vector3d::UnitZ())));
  };
  switch (phase_) {
    case OperatorPhase::look:
      if (t - phase_started_ >= config_.look_time) enter(OperatorPhase::activate, t);
      break;
    case OperatorPhase::activate:
      if (press_ticks_ == 1) {  // the controller latches on this tick
        X_O_C_latched_ = hand.X_O_C;
        X_B_EE_latched_ = arm.X_B_EE;
        torso_latched_ = robot.torso;
        X_B_target_ = arm.X_B_EE;
      }
      if (press_ticks_ >= kPressTicks && t - phase_started_ >= 0.2) {
        enter(OperatorPhase::pre_grasp, t);
      }
      break;
    case OperatorPhase::close:
    case OperatorPhase::open:
      if (t - phase_started_ >= config_.gripper_wait) {
        enter(phase_ == OperatorPhase::close ? OperatorPhase::lift : OperatorPhase::back_off, t);
      }
      break;
    case OperatorPhase::home:
      if (t - phase_started_ >= kHomeSettle) enter(OperatorPhase::done, t);
      break;
    case OperatorPhase::done:
    case OperatorPhase::failed:
      break;
    default: {
      const core::Vec3 goal_B = core::to_vec3(to_base(base, core::to_eigen(waypoint_W(phase_))));
      const bool at_place = phase_ >= OperatorPhase::carry;
      const core::Quat R_goal = approach_yaw(at_place ? place_approach_W_ : approach_W_);
      move_hand_toward(goal_B, R_goal, dt, robot);
      const Eigen::Vector3d p_B_error = core::to_eigen(goal_B) - core::to_eigen(arm.X_B_EE.p);
      const double error = p_B_error.norm();
      watch_headway(error, p_B_error, t);
      if (error <= config_.position_tolerance) {
        switch (phase_) {
          case OperatorPhase::pre_grasp:
            enter(OperatorPhase::grasp, t);
            break;
          case OperatorPhase::grasp:
            enter(OperatorPhase::close, t);
            break;
          case OperatorPhase::lift:
            enter(OperatorPhase::pull_back, t);
            break;
          case OperatorPhase::pull_back: {
            // The place point is approached from where the robot stands now.
            const Eigen::Vector3d from_base =
                core::to_eigen(p_W_place_grasp_) - Eigen::Vector3d(base.x, base.y, 0);
            place_approach_W_ = core::to_vec3(horizontal_unit(from_base));
            enter(OperatorPhase::carry, t);
            break;
          }
          case OperatorPhase::carry:
            enter(OperatorPhase::insert, t);
            break;
          case OperatorPhase::insert:
            enter(OperatorPhase::lower, t);
            break;
          case OperatorPhase::lower:
            enter(OperatorPhase::open, t);
            break;
          case OperatorPhase::back_off:
            enter(OperatorPhase::home, t);
            break;
          default:
            break;
        }
      }
    }
  }
  return input_;
}

}  // namespace bodyfollow::session
