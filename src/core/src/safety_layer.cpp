#include "bodyfollow/core/safety_layer.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "safety_arms.hpp"
#include "safety_base.hpp"
#include "safety_geometry.hpp"
#include "safety_joints.hpp"

namespace bodyfollow::core {
namespace {

const SafetyConfig& validated(const SafetyConfig& config) {
  const std::vector<config::Problem> problems = config::validate(config);
  if (problems.empty()) return config;
  std::ostringstream message;
  message << "invalid safety configuration (" << problems.size() << " problem"
          << (problems.size() == 1 ? "" : "s") << "):";
  for (const config::Problem& p : problems) message << "\n  " << p.path << ": " << p.message;
  throw std::invalid_argument(message.str());
}

WatchdogState watchdog_state(const WatchdogConfig& config, const InputTiming& timing, double& age) {
  age = 0.0;
  if (!timing.received) return WatchdogState::never_received;
  if (!std::isfinite(timing.now) || !std::isfinite(timing.last_arrival) ||
      timing.last_arrival > timing.now) {
    return WatchdogState::bad_time;
  }
  age = timing.now - timing.last_arrival;
  return age <= config.timeout ? WatchdogState::fresh : WatchdogState::stale;
}

// The world summary is usable when every pose and box is finite (laser points may be
// non-finite: no return; condition numbers are judged in stage 3).
bool world_valid(const SafetyWorld& w) {
  if (!std::isfinite(w.X_W_B.x) || !std::isfinite(w.X_W_B.y) || !std::isfinite(w.X_W_B.yaw)) {
    return false;
  }
  for (const ArmWorld& arm : w.arms) {
    if (!finite(arm.p_B_elbow) || !finite(arm.p_B_EE)) return false;
    if (arm.hand_point_count > kMaxHandPoints) return false;
    for (std::size_t k = 0; k < arm.hand_point_count; ++k) {
      if (!finite(arm.p_B_hand[k])) return false;
    }
  }
  for (const SafetyBox& box : w.furniture) {
    if (!valid_box(box)) return false;
  }
  if (w.has_fast_region) {
    const SafetyRegion& r = w.fast_region;
    if (!std::isfinite(r.min.x) || !std::isfinite(r.min.y) || !std::isfinite(r.max.x) ||
        !std::isfinite(r.max.y)) {
      return false;
    }
  }
  return true;
}

void withdraw_devices(OperatorInput& input) {
  input.headset.tracked = false;
  for (HandController& hand : input.hands) {
    hand.tracked = false;
    hand.touchpad = {};
  }
}

MotionBlocks all_blocked() {
  return {true, true, true, true, true, true, true, true};
}

bool all_finite(const PortJointArray& q, std::size_t first, std::size_t count) {
  for (std::size_t j = first; j < first + count; ++j) {
    if (!std::isfinite(q[j])) return false;
  }
  return true;
}

}  // namespace

SafetyLayer::SafetyLayer(const SafetyConfig& config) : config_(validated(config)) {}

GateResult SafetyLayer::gate(const SafetyWorld& world, const OperatorInput& input,
                             const InputTiming& timing, SafetyReport& report) noexcept {
  report = SafetyReport{};
  SafetyState& s = state_;
  GateResult r{input, {}};

  report.watchdog.state = watchdog_state(config_.watchdog, timing, report.watchdog.age);
  const bool fresh = report.watchdog.state == WatchdogState::fresh;
  report.watchdog.tripped = s.was_fresh && !fresh;
  report.watchdog.resumed = !s.was_fresh && fresh;
  s.was_fresh = fresh;

  s.world_valid = report.world_valid = world_valid(world);
  s.hold_all = !fresh || !s.world_valid;
  s.hold_arm = {};
  s.blocks = {};

  if (!s.world_valid) {
    s.mode = BaseSpeedMode::slow;
    s.elbow_alert = {};
    report.speed.mode = BaseSpeedMode::slow;
    s.blocks = all_blocked();
    for (ArmSafetyReport& arm : report.arms) arm.hold = ArmHold::world;
    s.hold_arm = {true, true};
  } else {
    s.mode = speed_mode(config_.speed_mode, world, s.mode, report.speed);
    bool torso_down = false;
    for (const Side side : kSides) {
      const std::size_t i = index(side);
      ArmSafetyReport& arm = report.arms[i];
      s.elbow_alert[i] = elbow_alert(config_.elbows, world, side, s.elbow_alert[i], arm.elbow);
      end_effector_blocks(config_.end_effectors, world, side, s.blocks, torso_down,
                          arm.end_effector);
      if (s.elbow_alert[i]) {
        s.hold_arm[i] = true;
        arm.hold = ArmHold::elbow;
        r.input.hands[i].tracked = false;
      }
    }
    s.blocks.torso_down = s.blocks.torso_down || torso_down;
    report.torso.down_blocked = torso_down;
  }

  if (!fresh) {
    withdraw_devices(r.input);
    s.blocks = all_blocked();
    for (ArmSafetyReport& arm : report.arms) arm.hold = ArmHold::watchdog;
    s.hold_arm = {true, true};
  } else if (!s.world_valid) {
    withdraw_devices(r.input);
  }
  r.perception.base_mode = s.mode;
  r.perception.blocked = s.blocks;
  report.blocks = s.blocks;
  report.torso.held = s.hold_all;

  SafetyAlerts& a = report.alerts;
  a.input_stale = !fresh;
  a.slow_mode = s.mode == BaseSpeedMode::slow;
  a.torso = report.torso.down_blocked;
  for (const Side side : kSides) {
    a.elbow[index(side)] = report.arms[index(side)].elbow.alert;
    a.wrist[index(side)] = report.arms[index(side)].end_effector.alert;
  }
  return r;
}

Commands SafetyLayer::filter(const SafetyWorld& world, const Commands& commands,
                             SafetyReport& report) noexcept {
  SafetyState& s = state_;
  Commands out = commands;

  // Base (measured even when held, so the report shows the obstacles).
  BaseSafetyReport& base = report.base;
  out.base = filter_base(config_.base, world, s.blocks, commands.base, scratch_, base);
  if (s.hold_all) {
    out.base = {};
    base.commanded = {};
    base.zeroed_watchdog = report.watchdog.state != WatchdogState::fresh;
    base.zeroed_world = !s.world_valid;
  }
  report.alerts.base_obstacle = base.nearest_clearance < config_.base.warning_distance;

  if (!commands.targets_valid) {
    // Nothing latched yet: the adapter sends no targets; velocities are zero already.
    out.torso.velocity = 0.0;
    return out;
  }
  if (!s.sent_valid) {
    s.torso_sent = commands.torso.position;
    for (const Side side : kSides) {
      s.X_B_EE_sent[index(side)] = commands.arms[index(side)].X_B_EE_target;
    }
    s.sent_valid = true;
  }

  // Torso.
  if (s.hold_all) {
    out.torso = {0.0, s.torso_sent};
  } else if (s.blocks.torso_down) {
    out.torso.velocity = std::max(0.0, out.torso.velocity);
    out.torso.position = std::max(out.torso.position, s.torso_sent);
  }
  if (!std::isfinite(out.torso.position)) out.torso.position = s.torso_sent;
  if (!std::isfinite(out.torso.velocity)) out.torso.velocity = 0.0;

  // Arms.
  for (const Side side : kSides) {
    const std::size_t i = index(side);
    ArmCommand& arm = out.arms[i];
    const bool hold = s.hold_all || (s.hold_arm[i] && arm.mode == ArmMode::active);
    if (hold) {
      if (arm.mode != ArmMode::paused && report.arms[i].hold == ArmHold::none) {
        report.arms[i].hold = ArmHold::elbow;
      }
      arm.mode = ArmMode::paused;
      arm.X_B_EE_target = s.X_B_EE_sent[i];
    } else if (arm.mode == ArmMode::active) {
      const Vec3* last = s.sent_valid && s.active_sent[i] ? &s.X_B_EE_sent[i].p : nullptr;
      arm.X_B_EE_target = filter_end_effector(config_.end_effectors, world, side, arm.X_B_EE_target,
                                              last, report.arms[i].end_effector);
      report.alerts.wrist[i] = report.alerts.wrist[i] || report.arms[i].end_effector.alert;
    }
    s.hold_arm[i] = hold;
    if (!finite(arm.X_B_EE_target.p)) {
      arm.X_B_EE_target = s.X_B_EE_sent[i];
      report.arms[i].hold = ArmHold::bad_target;
    }
    s.X_B_EE_sent[i] = arm.X_B_EE_target;
    s.active_sent[i] = arm.mode == ArmMode::active;
  }
  s.torso_sent = out.torso.position;
  return out;
}

LimitResult SafetyLayer::limit(const SafetyWorld& world, const JointProposal& proposal,
                               SafetyReport& report) noexcept {
  SafetyState& s = state_;
  LimitResult r;
  if (!s.joints_valid) {
    if (!all_finite(world.joint_positions, 0, kPortJointCount)) {
      report.joints_held = true;
      return r;
    }
    s.q_sent = world.joint_positions;
    s.joints_valid = true;
  }
  const JointLimitConfig& c = config_.joints;
  const double dt =
      std::isfinite(proposal.dt) ? std::clamp(proposal.dt, 0.0, c.max_time_step) : 0.0;
  const PortJointArray& target = proposal.targets.position;
  PortJointArray& q = r.targets.position;
  q = s.q_sent;

  // Torso.
  if (std::isfinite(target[port_joint::torso]) && !s.hold_all) {
    const JointBounds b{c.torso_lower + c.torso_margin, c.torso_upper - c.torso_margin,
                        c.torso_velocity, c.torso_max_step};
    q[port_joint::torso] = limit_joint(b, s.q_sent[port_joint::torso], target[port_joint::torso],
                                       dt, 1.0, 0, report.torso.joint);
  }
  // Head (held with the rest while the input is stale: the controller holds it too).
  if (all_finite(target, port_joint::head_pan, 2)) {
    for (std::size_t k = 0; k < 2; ++k) {
      const std::size_t j = port_joint::head_pan + k;
      const JointBounds b{c.head_lower[k] + c.head_margin, c.head_upper[k] - c.head_margin,
                          c.head_velocity[k], c.head_max_step};
      q[j] = limit_joint(b, s.q_sent[j], target[j], dt, 1.0, static_cast<unsigned>(k), report.head);
    }
  }
  // Arms: a held arm keeps its last target exactly; a non-finite proposal is not used.
  constexpr std::size_t kFirst[] = {port_joint::arm_left_first, port_joint::arm_right_first};
  for (const Side side : kSides) {
    const std::size_t i = index(side);
    ArmSafetyReport& arm = report.arms[i];
    double share = singularity_share(config_.singularity, world.arms[i].condition,
                                     proposal.condition_at_target[i], arm.singularity);
    if (proposal.joint_space_move[i]) share = arm.singularity.scale = 1.0;
    report.alerts.singular[i] = share < 1.0;
    if (s.hold_arm[i] || s.hold_all) continue;
    if (!all_finite(target, kFirst[i], kArmJointCount)) {
      arm.hold = ArmHold::bad_target;
      continue;
    }
    for (std::size_t k = 0; k < kArmJointCount; ++k) {
      const std::size_t j = kFirst[i] + k;
      const JointBounds b{c.arm_lower[k] + c.arm_margin[k], c.arm_upper[k] - c.arm_margin[k],
                          c.arm_velocity[k], c.arm_max_step};
      q[j] =
          limit_joint(b, s.q_sent[j], target[j], dt, share, static_cast<unsigned>(k), arm.joints);
    }
  }
  // Fingers: clamped into their range (the gripper controller limits their speed).
  for (std::size_t j = port_joint::gripper_left_first; j < kPortJointCount; ++j) {
    const auto bit = static_cast<unsigned>(j - port_joint::gripper_left_first);
    const double t = std::isfinite(target[j]) ? target[j] : s.q_sent[j];
    q[j] = std::clamp(t, c.finger_lower, c.finger_upper);
    if (q[j] != target[j]) report.fingers.position |= static_cast<std::uint16_t>(1u << bit);
  }
  s.q_sent = q;
  r.valid = true;
  return r;
}

}  // namespace bodyfollow::core
