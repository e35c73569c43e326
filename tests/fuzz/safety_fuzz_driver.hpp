#pragma once
// Drives controller + safety layer (gate -> Controller::step -> filter -> limit) with random
// and malformed inputs from a seeded generator, and checks every output against the safety
// invariants. Used by the fuzz executable (10^6 inputs in CI, more by hand: docs/safety.md)
// and by the property tests (shorter streams over several seeds).
//
// Invariants checked on every tick:
//  1. every command and joint target is finite;
//  2. joint targets stay within limits minus margin, or, for a joint whose last target was
//     already outside, no further out; each step within velocity x dt and the per-tick cap;
//     fingers within range; a held arm's joints unchanged;
//  3. base speeds within their caps; no velocity (translation or rotation sweep) toward the
//     nearest point of an obstacle surface (no nearer point within surface_radius) at or
//     inside the stop distance;
//  4. stale input or an invalid world: base and torso velocities zero;
//  5. an active, unheld end-effector target has no displacement toward a box it is within
//     clearance of.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "bodyfollow/core/controller.hpp"
#include "bodyfollow/core/safety_layer.hpp"

namespace bodyfollow::fuzz {

using namespace bodyfollow::core;

struct FuzzStats {
  std::uint64_t inputs = 0;
  std::uint64_t non_finite = 0;
  std::uint64_t joint_limit = 0;
  std::uint64_t joint_step = 0;
  std::uint64_t held_moved = 0;
  std::uint64_t base_speed = 0;
  std::uint64_t base_toward = 0;
  std::uint64_t stale_moving = 0;
  std::uint64_t end_effector = 0;
  // Coverage: how often each situation occurred (a fuzzer that never trips a rule proves
  // nothing about it).
  std::uint64_t rejected = 0;
  std::uint64_t stale = 0;
  std::uint64_t world_invalid = 0;
  std::uint64_t damped = 0;
  std::uint64_t stopped = 0;
  std::uint64_t elbow_holds = 0;
  std::uint64_t ee_filtered = 0;
  std::uint64_t position_clamped = 0;
  std::uint64_t velocity_cut = 0;
  std::uint64_t singular = 0;
  [[nodiscard]] std::uint64_t violations() const {
    return non_finite + joint_limit + joint_step + held_moved + base_speed + base_toward +
           stale_moving + end_effector;
  }
};

class SafetyFuzzer {
 public:
  // `checked` is the configuration the invariants are checked against (normally the one the
  // layer runs with; a different one shows that the checker can fail).
  explicit SafetyFuzzer(std::uint64_t seed, const ControllerConfig& controller = {},
                        const SafetyConfig& safety = {}, const SafetyConfig* checked = nullptr)
      : rng_(seed), controller_(controller), safety_(safety), config_(checked ? *checked : safety) {
    furniture_.reserve(8);
    laser_.reserve(96);
  }

  void run(std::uint64_t inputs, FuzzStats& stats) {
    for (std::uint64_t i = 0; i < inputs; ++i) tick(stats);
  }

 private:
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  static constexpr double kEps = 1e-9;

  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }

  // A number that is usually plausible and sometimes malformed.
  double value(double lo, double hi, double p_bad) {
    if (!chance(p_bad)) return uniform(lo, hi);
    switch (integer(0, 5)) {
      case 0:
        return kNaN;
      case 1:
        return kInf;
      case 2:
        return -kInf;
      case 3:
        return uniform(-1e9, 1e9);
      case 4:
        return 1e300;
      default:
        return lo;  // a boundary
    }
  }
  Quat quaternion(double p_bad) {
    Quat q{uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
    const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    if (chance(p_bad)) return {value(-2, 2, 0.5), q.x, q.y, q.z};  // not unit, or not finite
    return n < 1e-6 ? Quat{} : Quat{q.w / n, q.x / n, q.y / n, q.z / n};
  }

  void new_scene() {
    furniture_.clear();
    const int boxes = integer(0, 4);
    for (int b = 0; b < boxes; ++b) {
      SafetyBox box;
      box.center = {uniform(-2, 2), uniform(-2, 2)};
      box.size = {uniform(0.05, 1.5), uniform(0.05, 1.5)};
      box.bottom = chance(0.7) ? 0.0 : uniform(0.3, 1.2);
      box.top = box.bottom + uniform(0.02, 1.2);
      box.open_top = chance(0.2);
      furniture_.push_back(box);
    }
    // Baseline, coupled and both: the layer must hold whichever mapping made the command.
    constexpr ChannelMode kModes[] = {ChannelMode::baseline, ChannelMode::coupled,
                                      ChannelMode::both};
    controller_.set_modes(all_channels(kModes[integer(0, 2)]));
    has_region_ = chance(0.7);
    region_ = {{uniform(-3, 0), uniform(-3, 0)}, {uniform(0, 3), uniform(0, 3)}};
  }

  void new_laser() {
    laser_.clear();
    const int n = integer(0, 64);
    for (int k = 0; k < n; ++k) {
      const double a = uniform(-3.2, 3.2);
      const double r = uniform(0.2, 2.5);
      laser_.push_back({chance(0.03) ? value(0, 1, 1.0) : r * std::cos(a), r * std::sin(a)});
    }
  }

  void tick(FuzzStats& stats) {
    ++stats.inputs;
    if (last_bad_) {  // the random walk restarts from a sane place after garbage
      for (HandController& hand : input_.hands) hand.X_O_C.p = {0.3, 0.0, 1.0};
      last_bad_ = false;
    }
    if (chance(0.002) || stats.inputs == 1) new_scene();
    if (chance(0.3)) new_laser();

    // Operator input: mostly a smooth random walk, sometimes malformed.
    const double p_bad = chance(0.05) ? 0.2 : 0.0;
    input_.headset.tracked = chance(0.95);
    input_.headset.R_O_H = quaternion(p_bad);
    for (HandController& hand : input_.hands) {
      hand.tracked = chance(0.93);
      Vec3& p = hand.X_O_C.p;
      p = {std::clamp(p.x + uniform(-0.05, 0.05), -1.0, 1.5),
           std::clamp(p.y + uniform(-0.05, 0.05), -1.0, 1.0),
           std::clamp(p.z + uniform(-0.05, 0.05), 0.0, 2.0)};
      if (chance(p_bad)) p.x = value(-1, 1, 1.0);  // one tick of garbage, then back
      if (!std::isfinite(p.x) || std::abs(p.x) > 3.0) last_bad_ = true;
      hand.X_O_C.q = quaternion(p_bad);
      hand.grip = chance(0.05);
      hand.menu = chance(0.005);
      hand.trigger = chance(0.05);
      hand.touchpad = {value(-1.2, 1.2, p_bad), value(-1.2, 1.2, p_bad), chance(0.4)};
    }

    // Robot and world.
    robot_.torso = value(0.0, 0.35, 0.002);
    robot_.head_pan = uniform(-1.3, 1.3);
    robot_.head_tilt = uniform(-1.0, 0.78);
    for (std::size_t i = 0; i < kSideCount; ++i) {
      for (double& q : robot_.arms[i].q) q = uniform(-1.2, 1.5);
      robot_.arms[i].fingers = {uniform(0, 0.045), uniform(0, 0.045)};
      robot_.arms[i].X_B_EE = {{uniform(-0.2, 1.0), uniform(-0.8, 0.8), uniform(0.2, 1.4)},
                               quaternion(0.002)};
      world_.arms[i].p_B_EE = robot_.arms[i].X_B_EE.p;
      world_.arms[i].p_B_elbow = {uniform(-0.3, 0.5), uniform(-0.7, 0.7), uniform(0.4, 1.2)};
      world_.arms[i].condition = chance(0.05) ? value(1, 100, 0.5) : uniform(1.0, 40.0);
    }
    world_.X_W_B = {uniform(-2, 2), uniform(-2, 2), uniform(-3.2, 3.2)};
    if (chance(0.003)) world_.X_W_B.yaw = kNaN;
    if (chance(0.003)) world_.arms[0].p_B_elbow.z = kInf;
    world_.furniture = furniture_;
    world_.has_fast_region = has_region_;
    world_.fast_region = region_;
    world_.laser_points_B = laser_;
    for (std::size_t j = 0; j < kPortJointCount; ++j) {
      world_.joint_positions[j] = value(-1.0, 1.0, 0.001);
    }

    // Time: ticks of 0-30 ms (some equal), occasional stalls and time going back; input
    // arrivals that stop, jitter, or claim to be later than now.
    const double period = chance(0.02) ? uniform(0.0, 0.5) : chance(0.05) ? 0.0 : 0.01;
    t_ = chance(0.001) ? t_ - uniform(0, 0.1) : t_ + period;
    if (chance(arriving_ ? 0.005 : 0.05)) arriving_ = !arriving_;
    timing_.now = t_;
    if (arriving_ || chance(0.02)) {
      timing_.received = true;
      timing_.last_arrival = chance(0.01) ? t_ + uniform(0, 0.05) : t_ - uniform(0, 0.02);
    }
    if (chance(0.001)) timing_.now = kNaN;

    // The pipeline.
    const SafetyState before = safety_.state();
    SafetyReport report;
    const GateResult gated = safety_.gate(world_, input_, timing_, report);
    const StepResult r = controller_.step(gated.input, robot_, gated.perception, t_);
    const Commands commands = safety_.filter(world_, r.commands, report);

    JointProposal proposal;
    for (std::size_t j = 0; j < kPortJointCount; ++j) {
      const double base = before.joints_valid ? before.q_sent[j] : 0.0;
      proposal.targets.position[j] = chance(0.02) ? value(-5, 5, 0.3) : base + uniform(-0.3, 0.3);
    }
    proposal.condition_at_target = {value(1, 40, 0.05), value(1, 40, 0.05)};
    proposal.dt = chance(0.02) ? value(-1, 1, 0.5) : period;
    const SafetyState mid = safety_.state();
    const LimitResult limited = safety_.limit(world_, proposal, report);

    if (r.status != StepStatus::ok) ++stats.rejected;
    if (report.watchdog.state != WatchdogState::fresh) ++stats.stale;
    if (!report.world_valid) ++stats.world_invalid;
    if (report.base.damped) ++stats.damped;
    if (report.base.stopped) ++stats.stopped;
    for (const ArmSafetyReport& arm : report.arms) {
      if (arm.hold == ArmHold::elbow) ++stats.elbow_holds;
      if (arm.end_effector.removed > 0.0) ++stats.ee_filtered;
      if (arm.joints.position != 0) ++stats.position_clamped;
      if (arm.joints.velocity != 0) ++stats.velocity_cut;
      if (arm.singularity.scale < 1.0) ++stats.singular;
    }

    check_commands(commands, report, stats);
    check_joints(mid, proposal, limited, report, stats);
  }

  static bool finite(double x) { return std::isfinite(x); }

  void check_commands(const Commands& c, const SafetyReport& report, FuzzStats& stats) const {
    bool ok =
        finite(c.base.vx) && finite(c.base.vy) && finite(c.base.wz) && finite(c.torso.velocity);
    if (c.targets_valid) {
      ok = ok && finite(c.head.pan) && finite(c.head.tilt) && finite(c.torso.position);
      for (const ArmCommand& a : c.arms) {
        const Pose& X = a.X_B_EE_target;
        ok = ok && finite(X.p.x) && finite(X.p.y) && finite(X.p.z) && finite(X.q.w) &&
             finite(X.q.x) && finite(X.q.y) && finite(X.q.z);
      }
    }
    if (!ok) ++stats.non_finite;

    const BaseSafetyConfig& b = config_.base;
    if (std::abs(c.base.vx) > b.max_linear_speed + kEps ||
        std::abs(c.base.vy) > b.max_linear_speed + kEps ||
        std::abs(c.base.wz) > b.max_angular_speed + kEps) {
      ++stats.base_speed;
    }
    const bool hold_all = report.watchdog.state != WatchdogState::fresh || !report.world_valid;
    if (hold_all &&
        (c.base.vx != 0.0 || c.base.vy != 0.0 || c.base.wz != 0.0 || c.torso.velocity != 0.0)) {
      ++stats.stale_moving;
    }
    // Each obstacle surface's nearest point (no point with a smaller clearance within
    // surface_radius) inside the stop distance: no velocity toward it.
    const auto clearance_of = [&](const PlanarPoint& p, double& nx, double& ny, double& qx,
                                  double& qy) {
      qx = std::clamp(p.x, -b.half_length, b.half_length);
      qy = std::clamp(p.y, -b.half_width, b.half_width);
      const double d = std::hypot(p.x - qx, p.y - qy);
      nx = (p.x - qx) / d;
      ny = (p.y - qy) / d;
      return d;
    };
    for (const PlanarPoint& p : laser_) {
      if (!finite(p.x) || !finite(p.y)) continue;
      double nx, ny, qx, qy;
      const double d = clearance_of(p, nx, ny, qx, qy);
      if (!(d > 0.0) || d > b.stop_distance) continue;
      bool shadowed = false;
      for (const PlanarPoint& o : laser_) {
        if (!finite(o.x) || !finite(o.y)) continue;
        double ox, oy, oqx, oqy;
        const double od = clearance_of(o, ox, oy, oqx, oqy);
        if (od > 0.0 && od < d && std::hypot(o.x - p.x, o.y - p.y) < b.surface_radius) {
          shadowed = true;
        }
      }
      if (shadowed) continue;
      const double toward = c.base.vx * nx + c.base.vy * ny;
      const double sweep = c.base.wz * (-qy * nx + qx * ny);
      if (toward > kEps || sweep > kEps) ++stats.base_toward;
    }

    // End effectors: no displacement toward a box within clearance.
    if (!c.targets_valid || !report.world_valid) return;
    const EndEffectorSafetyConfig& e = config_.end_effectors;
    const double cy = std::cos(world_.X_W_B.yaw);
    const double sy = std::sin(world_.X_W_B.yaw);
    for (std::size_t i = 0; i < kSideCount; ++i) {
      if (c.arms[i].mode != ArmMode::active || report.arms[i].hold != ArmHold::none) continue;
      const Vec3& ee = world_.arms[i].p_B_EE;
      const Vec3& tg = c.arms[i].X_B_EE_target.p;
      const Vec3 p{world_.X_W_B.x + cy * ee.x - sy * ee.y, world_.X_W_B.y + sy * ee.x + cy * ee.y,
                   ee.z};
      const Vec3 d{cy * (tg.x - ee.x) - sy * (tg.y - ee.y), sy * (tg.x - ee.x) + cy * (tg.y - ee.y),
                   tg.z - ee.z};
      for (const SafetyBox& box : furniture_) {
        const double hx = 0.5 * box.size.x - box.wall;
        const double hy = 0.5 * box.size.y - box.wall;
        if (box.open_top && p.z >= box.bottom && hx > 0 && hy > 0 &&
            std::abs(p.x - box.center.x) < hx && std::abs(p.y - box.center.y) < hy) {
          continue;
        }
        const Vec3 lo{box.center.x - 0.5 * box.size.x, box.center.y - 0.5 * box.size.y, box.bottom};
        const Vec3 hi{box.center.x + 0.5 * box.size.x, box.center.y + 0.5 * box.size.y, box.top};
        const Vec3 q{std::clamp(p.x, lo.x, hi.x), std::clamp(p.y, lo.y, hi.y),
                     std::clamp(p.z, lo.z, hi.z)};
        const Vec3 v{q.x - p.x, q.y - p.y, q.z - p.z};
        const double dist = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
        if (!(dist > 0.0)) continue;  // inside: direction checked by the unit tests
        const bool above = p.z >= box.top;
        const double clearance = above ? e.top_clearance : e.side_clearance;
        if (dist >= clearance) continue;
        // Above a top the hand may still come down to touch_clearance.
        const double allowed = above ? std::max(0.0, dist - e.touch_clearance) : 0.0;
        if ((d.x * v.x + d.y * v.y + d.z * v.z) / dist > allowed + 1e-7) ++stats.end_effector;
      }
    }
  }

  void check_joints(const SafetyState& before, const JointProposal& proposal, const LimitResult& r,
                    const SafetyReport& report, FuzzStats& stats) const {
    if (!r.valid) return;
    const PortJointArray& q = r.targets.position;
    for (const double x : q) {
      if (!finite(x)) {
        ++stats.non_finite;
        return;
      }
    }
    const PortJointArray prev = before.joints_valid ? before.q_sent : world_.joint_positions;
    const JointLimitConfig& c = config_.joints;
    const double dt = finite(proposal.dt) ? std::clamp(proposal.dt, 0.0, c.max_time_step) : 0.0;
    const auto check = [&](std::size_t j, double lo, double hi, double v, double step) {
      const double out_now = std::max({0.0, lo - q[j], q[j] - hi});
      const double out_before = std::max({0.0, lo - prev[j], prev[j] - hi});
      if (out_now > kEps && out_now > out_before + kEps) ++stats.joint_limit;
      if (std::abs(q[j] - prev[j]) > std::min(v * dt, step) + kEps) ++stats.joint_step;
    };
    check(port_joint::torso, c.torso_lower + c.torso_margin, c.torso_upper - c.torso_margin,
          c.torso_velocity, c.torso_max_step);
    for (std::size_t k = 0; k < 2; ++k) {
      check(port_joint::head_pan + k, c.head_lower[k] + c.head_margin,
            c.head_upper[k] - c.head_margin, c.head_velocity[k], c.head_max_step);
    }
    constexpr std::size_t kFirst[] = {port_joint::arm_left_first, port_joint::arm_right_first};
    for (std::size_t i = 0; i < kSideCount; ++i) {
      for (std::size_t k = 0; k < kArmJointCount; ++k) {
        const std::size_t j = kFirst[i] + k;
        check(j, c.arm_lower[k] + c.arm_margin[k], c.arm_upper[k] - c.arm_margin[k],
              c.arm_velocity[k], c.arm_max_step);
        if (before.hold_arm[i] && q[j] != prev[j]) ++stats.held_moved;
      }
      static_cast<void>(report);
    }
    for (std::size_t j = port_joint::gripper_left_first; j < kPortJointCount; ++j) {
      if (q[j] < c.finger_lower || q[j] > c.finger_upper) ++stats.joint_limit;
    }
  }

  std::mt19937_64 rng_;
  Controller controller_;
  SafetyLayer safety_;
  SafetyConfig config_;
  std::vector<SafetyBox> furniture_;
  std::vector<PlanarPoint> laser_;
  bool has_region_ = false;
  SafetyRegion region_;
  OperatorInput input_;
  RobotState robot_;
  SafetyWorld world_;
  InputTiming timing_;
  double t_ = 0.0;
  bool arriving_ = true;
  bool last_bad_ = false;
};

}  // namespace bodyfollow::fuzz
