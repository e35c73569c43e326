#include "arm_clutch.hpp"

#include <cmath>

#include "bodyfollow/core/eigen_conversions.hpp"

namespace bodyfollow::core {
namespace {

bool at_home(const ArmJoints& q, const ArmConfig& config) {
  for (std::size_t i = 0; i < kArmJointCount; ++i) {
    if (std::abs(q[i] - config.home[i]) > config.home_tolerance) return false;
  }
  return true;
}

void latch(const HandController& hand, const ArmMeasurement& measured, double torso,
           ArmClutchState& state) {
  state.X_O_C_latched = normalized(hand.X_O_C);
  state.X_B_EE_latched = normalized(measured.X_B_EE);
  state.torso_latched = torso;
  state.latched = true;
  // The latch tick's target is the measured pose itself, bit for bit: no jump.
  state.X_B_EE_target = state.X_B_EE_latched;
}

// Target = latched EE moved by the controller's displacement since the latch (translation
// scaled, rotation relative), plus the torso's travel when the target rides with the torso.
Pose follow(const ArmConfig& config, const HandController& hand, double torso,
            const ArmClutchState& state) {
  const Eigen::Vector3d dp = to_eigen(hand.X_O_C.p) - to_eigen(state.X_O_C_latched.p);
  Eigen::Vector3d p = to_eigen(state.X_B_EE_latched.p) + config.translation_scale * dp;
  if (config.target_follows_torso) p.z() += torso - state.torso_latched;
  Eigen::Quaterniond q = to_eigen(state.X_B_EE_latched.q);
  if (config.follow_rotation) {
    const Eigen::Quaterniond q_C = to_eigen(hand.X_O_C.q).normalized();
    q = (q_C * to_eigen(state.X_O_C_latched.q).conjugate()) * q;
    q.normalize();
  }
  return {to_vec3(p), to_quat(q)};
}

}  // namespace

Pose normalized(const Pose& X) noexcept {
  return {X.p, to_quat(to_eigen(X.q).normalized())};
}

void update_arm(const ArmConfig& config, const HandController& hand, const ButtonEdges& edges,
                const ArmMeasurement& measured, double torso, double t, ArmClutchState& state,
                ArmCommand& command, ArmExplanation& why) noexcept {
  why.tracked = hand.tracked;
  if (edges.menu) {
    if (state.mode != ArmMode::homing) {
      state.mode = ArmMode::homing;
      state.homing_started = t;
      why.transition = ArmTransition::homing_started;
    }
  } else if (edges.grip) {
    if (state.mode == ArmMode::active) {
      state.mode = ArmMode::paused;
      why.transition = ArmTransition::paused;
    } else {
      state.mode = ArmMode::active;
      state.latched = false;
      why.transition = ArmTransition::activated;
    }
  } else if (state.mode == ArmMode::homing) {
    if (at_home(measured.q, config)) {
      state.mode = ArmMode::paused;
      why.transition = ArmTransition::homed;
    } else if (t - state.homing_started >= config.home_timeout) {
      state.mode = ArmMode::paused;
      why.transition = ArmTransition::homing_timed_out;
    }
  }

  if (state.mode == ArmMode::active) {
    if (!hand.tracked) {
      if (state.latched && why.transition == ArmTransition::none) {
        why.transition = ArmTransition::tracking_lost;
      }
      state.latched = false;
      why.rule = Rule::tracking_lost;
    } else if (!state.latched) {
      latch(hand, measured, torso, state);
      if (why.transition == ArmTransition::none) why.transition = ArmTransition::tracking_regained;
      why.rule = Rule::clutch;
    } else {
      state.X_B_EE_target = follow(config, hand, torso, state);
      why.rule = Rule::clutch;
    }
  } else {
    state.latched = false;
  }

  if (edges.trigger) {
    if (state.mode == ArmMode::active) {
      state.gripper =
          state.gripper == GripperCommand::open ? GripperCommand::closed : GripperCommand::open;
      why.gripper_toggled = true;
    } else {
      why.trigger_ignored = true;
    }
  }

  why.in_active_set = state.mode == ArmMode::active && hand.tracked;
  command.mode = state.mode;
  command.X_B_EE_target = state.X_B_EE_target;
  command.q_home = config.home;
  command.gripper = state.gripper;
}

}  // namespace bodyfollow::core
