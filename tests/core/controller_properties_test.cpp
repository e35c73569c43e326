// Properties of the step over random input sequences (rapidcheck). The seed is fixed (set
// RC_PARAMS="seed=N" to explore others); a failure prints the shrunk counterexample.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <vector>

#include "bodyfollow/core/controller.hpp"
#include "bodyfollow/core/eigen_conversions.hpp"

namespace bodyfollow::core {
namespace {

const bool kSeeded = [] { return setenv("RC_PARAMS", "seed=20260611", 0) == 0; }();

// ---- generators -------------------------------------------------------------------------

rc::Gen<double> uniform(double lo, double hi) {
  return rc::gen::map(rc::gen::inRange(0, 1 << 20), [lo, hi](int k) {
    return lo + (hi - lo) * static_cast<double>(k) / static_cast<double>(1 << 20);
  });
}

rc::Gen<Vec3> position(double lo, double hi) {
  return rc::gen::apply(
      [](double x, double y, double z) {
        return Vec3{x, y, z};
      },
      uniform(lo, hi), uniform(lo, hi), uniform(lo, hi));
}

rc::Gen<Quat> unit_quaternion() {
  return rc::gen::apply(
      [](double w, double x, double y, double z) {
        const double n = std::sqrt(w * w + x * x + y * y + z * z);
        return n < 1e-3 ? Quat{} : Quat{w / n, x / n, y / n, z / n};
      },
      uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
}

rc::Gen<bool> sometimes(int percent) {
  return rc::gen::map(rc::gen::inRange(0, 100), [percent](int k) { return k < percent; });
}

rc::Gen<HandController> hand() {
  return rc::gen::apply(
      [](bool tracked, Vec3 p, Quat q, bool grip, bool menu, bool trigger, double x, double y,
         bool pressed) {
        return HandController{tracked, {p, q}, grip, menu, trigger, {x, y, pressed}};
      },
      sometimes(90), position(-1.0, 1.5), unit_quaternion(), sometimes(15), sometimes(3),
      sometimes(10), uniform(-1.2, 1.2), uniform(-1.2, 1.2), sometimes(30));
}

rc::Gen<ArmMeasurement> arm() {
  return rc::gen::apply(
      [](Vec3 p, Quat q, double q0, bool home) {
        ArmMeasurement a;
        a.q = home ? ArmConfig{}.home : ArmJoints{q0, q0, q0, q0, q0, q0, q0};
        a.fingers = {0.02, 0.02};
        a.X_B_EE = {p, q};
        return a;
      },
      position(-0.5, 1.4), unit_quaternion(), uniform(-2, 2), sometimes(30));
}

struct Tick {
  OperatorInput input;
  RobotState robot;
  Perception perception;
  double dt = 0.01;
};

rc::Gen<Tick> tick() {
  return rc::gen::apply(
      [](bool head_tracked, Quat R, HandController l, HandController r, ArmMeasurement al,
         ArmMeasurement ar, double torso, double pan, double tilt, bool slow, int blocks,
         double dt) {
        Tick k;
        k.input.headset = {head_tracked, R};
        k.input.hands = {l, r};
        k.robot.torso = torso;
        k.robot.head_pan = pan;
        k.robot.head_tilt = tilt;
        k.robot.arms = {al, ar};
        k.perception.base_mode = slow ? BaseSpeedMode::slow : BaseSpeedMode::fast;
        MotionBlocks& b = k.perception.blocked;
        b.forward = blocks & 1;
        b.backward = blocks & 2;
        b.left = blocks & 4;
        b.right = blocks & 8;
        b.turn_left = blocks & 16;
        b.turn_right = blocks & 32;
        b.torso_up = blocks & 64;
        b.torso_down = blocks & 128;
        k.dt = dt;
        return k;
      },
      sometimes(90), unit_quaternion(), hand(), hand(), arm(), arm(), uniform(-0.05, 0.4),
      uniform(-1.5, 1.5), uniform(-1.2, 1.0), sometimes(30),
      rc::gen::weightedOneOf<int>({{8, rc::gen::just(0)}, {2, rc::gen::inRange(0, 256)}}),
      uniform(0.0, 0.15));
}

rc::Gen<std::vector<Tick>> session() {
  return rc::gen::resize(40, rc::gen::nonEmpty(rc::gen::container<std::vector<Tick>>(tick())));
}

rc::Gen<ChannelMode> mode() {
  return rc::gen::element(ChannelMode::baseline, ChannelMode::coupled, ChannelMode::both);
}

// A valid configuration with its knobs varied: modes, speeds, hysteresis, region signal.
rc::Gen<ControllerConfig> config() {
  return rc::gen::apply(
      [](ChannelMode a, ChannelMode b, ChannelMode c, ChannelMode d, double v_T, double h_m,
         double h_tilt, bool measured, double scale, bool follows_torso, double filter) {
        ControllerConfig cfg;
        cfg.modes = {a, b, c, d};
        cfg.torso.speed = v_T;
        cfg.manipulation_coupling.hysteresis = h_m;
        cfg.perception_coupling.tilt_hysteresis = h_tilt;
        cfg.perception_coupling.pan_hysteresis = h_tilt;
        cfg.manipulation_coupling.signal = measured ? ArmSignal::measured : ArmSignal::target;
        cfg.arms.translation_scale = scale;
        cfg.arms.target_follows_torso = follows_torso;
        cfg.head.filter_time_constant = filter;
        return cfg;
      },
      mode(), mode(), mode(), mode(), uniform(0.001, 0.07), uniform(0.0, 0.1), uniform(0.0, 0.3),
      sometimes(30), uniform(0.5, 3.0), sometimes(50), rc::gen::element(0.0, 0.0, 0.05, 0.3));
}

// ---- helpers ----------------------------------------------------------------------------

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool finite(const Quat& q) {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}
bool finite(const Term& t) {
  return std::isfinite(t.signal) && std::isfinite(t.threshold) && std::isfinite(t.value);
}
bool finite(const CommandExplanation& e) {
  return std::isfinite(e.value) && finite(e.cause);
}

bool all_finite(const StepResult& r) {
  const Commands& c = r.commands;
  bool ok = std::isfinite(c.head.pan) && std::isfinite(c.head.tilt) &&
            std::isfinite(c.torso.velocity) && std::isfinite(c.torso.position) &&
            std::isfinite(c.base.vx) && std::isfinite(c.base.vy) && std::isfinite(c.base.wz);
  for (const ArmCommand& a : c.arms) {
    ok = ok && finite(a.X_B_EE_target.p) && finite(a.X_B_EE_target.q);
  }
  const Explanation& e = r.explanation;
  ok = ok && std::isfinite(e.dt) && finite(e.torso) && finite(e.base_vx) && finite(e.base_vy) &&
       finite(e.base_wz) && finite(e.rotation_term) && finite(e.torso_terms.head) &&
       std::isfinite(e.torso_terms.sum) && std::isfinite(e.head.yaw) &&
       std::isfinite(e.head.elevation);
  for (const Side s : kSides) {
    ok = ok && finite(e.torso_terms.arms[index(s)]) && finite(e.arms[index(s)].p_signal);
    for (const Term& t : e.reach.arms[index(s)]) ok = ok && finite(t);
  }
  return ok;
}

// Runs a session, calling check(result, tick, controller-before) after every step.
template <class Check>
void run(const ControllerConfig& cfg, const std::vector<Tick>& ticks, Check check) {
  Controller controller(cfg);
  double t = 0.0;
  for (const Tick& k : ticks) {
    t += k.dt;
    const ControllerState before = controller.state();
    const StepResult r = controller.step(k.input, k.robot, k.perception, t);
    check(r, k, before, controller);
  }
}

// ---- properties -------------------------------------------------------------------------

RC_GTEST_PROP(Properties, TorsoRateNeverExceedsVT, ()) {
  const ControllerConfig cfg = *config();
  run(cfg, *session(), [&](const StepResult& r, const Tick&, const ControllerState&, auto&) {
    RC_ASSERT(std::abs(r.commands.torso.velocity) <= cfg.torso.speed);
  });
}

RC_GTEST_PROP(Properties, OutputsAreFiniteForFiniteInputs, ()) {
  const ControllerConfig cfg = *config();
  run(cfg, *session(), [&](const StepResult& r, const Tick&, const ControllerState&, auto&) {
    RC_ASSERT(r.status == StepStatus::ok);
    RC_ASSERT(all_finite(r));
  });
}

// Coupled mode, no hysteresis: the oracle reads each active arm's target against the region
// and applies the paper's priority independently of the controller's own bookkeeping.
RC_GTEST_PROP(Properties, CoupledTranslationIsOneAxisInPriorityOrder, ()) {
  ControllerConfig cfg;
  cfg.modes = all_channels(ChannelMode::coupled);
  const ManipulationCouplingConfig& w = cfg.manipulation_coupling;
  run(cfg, *session(), [&](const StepResult& r, const Tick& k, const ControllerState&, auto&) {
    const BaseTwist& b = r.commands.base;
    RC_ASSERT(!(b.vx != 0.0 && b.vy != 0.0));
    bool backward = false, forward = false, left = false, right = false;
    for (const Side s : kSides) {
      const ArmCommand& a = r.commands.arms[index(s)];
      if (a.mode != ArmMode::active || !k.input.hands[index(s)].tracked) continue;
      const Vec3& p = a.X_B_EE_target.p;
      backward |= p.x < w.x_min;
      forward |= p.x > w.x_max;
      left |= p.y > w.y_max;
      right |= p.y < w.y_min;
    }
    const double v = cfg.base.translation_speed(k.perception.base_mode);
    double vx = 0.0, vy = 0.0;
    if (backward) {
      vx = -v;
    } else if (left != right) {
      vy = left ? v : -v;
    } else if (!left && forward) {
      vx = v;
    }
    const MotionBlocks& bl = k.perception.blocked;
    if ((vx > 0 && bl.forward) || (vx < 0 && bl.backward)) vx = 0.0;
    if ((vy > 0 && bl.left) || (vy < 0 && bl.right)) vy = 0.0;
    RC_ASSERT(b.vx == vx);
    RC_ASSERT(b.vy == vy);
  });
}

// A paused or homing arm's controller and end effector can be anywhere: nothing changes.
RC_GTEST_PROP(Properties, PausedOrHomingArmNeverContributes, ()) {
  const ControllerConfig cfg = *config();
  const Vec3 elsewhere_ee = *position(-0.5, 1.4);
  const Vec3 elsewhere_hand = *position(-1.0, 1.5);
  run(cfg, *session(),
      [&](const StepResult& r, const Tick& k, const ControllerState& before, const Controller&) {
        for (const Side s : kSides) {
          if (r.commands.arms[index(s)].mode == ArmMode::active) continue;
          Tick moved = k;
          moved.robot.arms[index(s)].X_B_EE.p = elsewhere_ee;
          moved.input.hands[index(s)].X_O_C.p = elsewhere_hand;
          Controller twin(cfg);
          twin.restore(before);
          const StepResult r2 =
              twin.step(moved.input, moved.robot, moved.perception, before.t_previous + k.dt);
          RC_ASSERT(r2.commands.base == r.commands.base);
          RC_ASSERT(r2.commands.torso == r.commands.torso);
          RC_ASSERT(r2.explanation.torso == r.explanation.torso);
        }
      });
}

// Whenever an arm latches (activation, tracking regained) its target is the measured pose,
// and a hand that does not move afterwards (torso still) leaves the target where it is.
RC_GTEST_PROP(Properties, ReactivationProducesNoTargetJump, ()) {
  ControllerConfig cfg = *config();
  run(cfg, *session(),
      [&](const StepResult& r, const Tick& k, const ControllerState&,
          const Controller& controller) {
        for (const Side s : kSides) {
          const std::size_t i = index(s);
          const ArmExplanation& why = r.explanation.arms[i];
          const bool latches =
              (why.transition == ArmTransition::activated && k.input.hands[i].tracked) ||
              why.transition == ArmTransition::tracking_regained;
          if (!latches) continue;
          const Pose& target = r.commands.arms[i].X_B_EE_target;
          const Pose& measured = k.robot.arms[i].X_B_EE;
          RC_ASSERT(target.p == measured.p);
          RC_ASSERT(to_eigen(target.q).isApprox(to_eigen(measured.q), 1e-12));
          // Next tick: same hand, same robot, no button: the target stays.
          Tick still = k;
          for (HandController& h : still.input.hands) h.grip = h.menu = h.trigger = false;
          Controller twin(cfg);
          twin.restore(controller.state());
          const StepResult next = twin.step(still.input, still.robot, still.perception,
                                            controller.state().t_previous + 0.01);
          const Pose& held = next.commands.arms[i].X_B_EE_target;
          RC_ASSERT(std::abs(held.p.x - target.p.x) < 1e-12);
          RC_ASSERT(std::abs(held.p.y - target.p.y) < 1e-12);
          RC_ASSERT(std::abs(held.p.z - target.p.z) < 1e-12);
          RC_ASSERT(to_eigen(held.q).isApprox(to_eigen(target.q), 1e-12));
        }
      });
}

// ---- rejection --------------------------------------------------------------------------

enum class Corruption { nan, plus_inf, minus_inf, scaled_quaternion };

struct Fault {
  InputField field;
  int component;  // which number of the field
  Corruption kind;
  double scale;  // for scaled_quaternion
};

rc::Gen<Fault> fault() {
  return rc::gen::apply(
      [](int field, int component, int kind, double scale, bool above) {
        return Fault{static_cast<InputField>(field), component, static_cast<Corruption>(kind),
                     above ? 1.0 + scale : 1.0 - scale};
      },
      rc::gen::inRange(static_cast<int>(InputField::headset_orientation),
                       static_cast<int>(InputField::odometry) + 1),
      rc::gen::inRange(0, 7), rc::gen::inRange(0, 4), uniform(0.01, 0.5),
      rc::gen::arbitrary<bool>());
}

// Applies the fault; returns the status it must produce.
StepStatus corrupt(Tick& k, const Fault& f) {
  const double bad = f.kind == Corruption::nan        ? std::numeric_limits<double>::quiet_NaN()
                     : f.kind == Corruption::plus_inf ? std::numeric_limits<double>::infinity()
                                                      : -std::numeric_limits<double>::infinity();
  const auto quat = [&](Quat& q) {
    if (f.kind == Corruption::scaled_quaternion) {
      q = {q.w * f.scale, q.x * f.scale, q.y * f.scale, q.z * f.scale};
      return StepStatus::rejected_non_unit_quaternion;
    }
    double* c[] = {&q.w, &q.x, &q.y, &q.z};
    *c[f.component % 4] = bad;
    return StepStatus::rejected_non_finite;
  };
  const auto pose = [&](Pose& X) {
    if (f.kind == Corruption::scaled_quaternion || f.component >= 3) return quat(X.q);
    double* c[] = {&X.p.x, &X.p.y, &X.p.z};
    *c[f.component] = bad;
    return StepStatus::rejected_non_finite;
  };
  const auto number = [&](double& x) {
    x = bad;
    return StepStatus::rejected_non_finite;
  };
  auto& hands = k.input.hands;
  auto& arms = k.robot.arms;
  switch (f.field) {
    case InputField::headset_orientation:
      k.input.headset.tracked = true;
      return quat(k.input.headset.R_O_H);
    case InputField::hand_pose_left:
      hands[0].tracked = true;
      return pose(hands[0].X_O_C);
    case InputField::hand_pose_right:
      hands[1].tracked = true;
      return pose(hands[1].X_O_C);
    case InputField::touchpad_left:
      return number(f.component % 2 ? hands[0].touchpad.x : hands[0].touchpad.y);
    case InputField::touchpad_right:
      return number(f.component % 2 ? hands[1].touchpad.x : hands[1].touchpad.y);
    case InputField::torso:
      return number(k.robot.torso);
    case InputField::head_joints:
      return number(f.component % 2 ? k.robot.head_pan : k.robot.head_tilt);
    case InputField::arm_joints_left:
      return number(arms[0].q[f.component % 7]);
    case InputField::arm_joints_right:
      return number(arms[1].q[f.component % 7]);
    case InputField::fingers_left:
      return number(arms[0].fingers[f.component % 2]);
    case InputField::fingers_right:
      return number(arms[1].fingers[f.component % 2]);
    case InputField::end_effector_left:
      return pose(arms[0].X_B_EE);
    case InputField::end_effector_right:
      return pose(arms[1].X_B_EE);
    case InputField::odometry: {
      double* c[] = {&k.robot.odometry.x,  &k.robot.odometry.y,  &k.robot.odometry.yaw,
                     &k.robot.odometry.vx, &k.robot.odometry.vy, &k.robot.odometry.wz};
      return number(*c[f.component % 6]);
    }
    default:
      return StepStatus::ok;
  }
}

bool is_quaternion_field(InputField f) {
  return f == InputField::headset_orientation || f == InputField::hand_pose_left ||
         f == InputField::hand_pose_right || f == InputField::end_effector_left ||
         f == InputField::end_effector_right;
}

RC_GTEST_PROP(Properties, CorruptInputIsRejectedWithStatusAndSafeHold, ()) {
  const ControllerConfig cfg = *config();
  const std::vector<Tick> prefix = *session();
  Tick bad = *tick();
  Fault f = *fault();
  if (f.kind == Corruption::scaled_quaternion && !is_quaternion_field(f.field)) {
    f.kind = Corruption::nan;
  }
  const StepStatus expected = corrupt(bad, f);

  Controller controller(cfg);
  double t = 0.0;
  for (const Tick& k : prefix) {
    t += k.dt;
    static_cast<void>(controller.step(k.input, k.robot, k.perception, t));
  }
  const ControllerState before = controller.state();
  const StepResult r = controller.step(bad.input, bad.robot, bad.perception, t + bad.dt);

  RC_ASSERT(r.status == expected);
  RC_ASSERT(r.fault.field == f.field);
  RC_ASSERT(controller.state() == before);
  const Commands& c = r.commands;
  RC_ASSERT(c.base == BaseTwist{});
  RC_ASSERT(c.torso.velocity == 0.0);
  RC_ASSERT(c.torso.position == before.torso_target);
  RC_ASSERT(c.head == before.head);
  for (const Side s : kSides) {
    RC_ASSERT(c.arms[index(s)].X_B_EE_target == before.arms[index(s)].X_B_EE_target);
    RC_ASSERT(c.arms[index(s)].mode == before.arms[index(s)].mode);
    RC_ASSERT(c.arms[index(s)].gripper == before.arms[index(s)].gripper);
  }
  RC_ASSERT(r.presses.count == 0);
  RC_ASSERT(r.explanation.torso.rule == Rule::safe_hold);
}

RC_GTEST_PROP(Properties, TimeGoingBackIsRejectedWithSafeHold, ()) {
  const std::vector<Tick> prefix = *session();
  const double back = *uniform(1e-6, 1.0);
  Controller controller(ControllerConfig{});
  double t = 10.0;
  for (const Tick& k : prefix) {
    t += k.dt;
    static_cast<void>(controller.step(k.input, k.robot, k.perception, t));
  }
  const ControllerState before = controller.state();
  const Tick& k = prefix.back();
  const StepResult r = controller.step(k.input, k.robot, k.perception, t - back);
  RC_ASSERT(r.status == StepStatus::rejected_time_went_back);
  RC_ASSERT(controller.state() == before);
  RC_ASSERT(r.commands.base == BaseTwist{});
  RC_ASSERT(r.commands.torso.velocity == 0.0);
}

}  // namespace
}  // namespace bodyfollow::core
