// `bodyfollow bench controller [--json]`: time per Controller::step, the decision of one
// control tick (inverse kinematics excluded: it runs after the step, in another module).
//
// A recorded-like session of realistic, varied inputs is generated first (seeded): the
// headset sweeps past the pan and tilt thresholds, both hands wander in and out of the
// workspace region, grips, triggers, menus and touchpads are pressed, the base mode and
// the obstacle blocks change, and now and then an input is corrupt (rejected ticks). The
// robot follows the commands ideally (measured pose = last target), so the coupling rules
// see what they would in use. Each tick is timed on its own with steady_clock; the figures
// are the median and the 99th percentile over all ticks, per mode set, beside the clock's
// own cost, against the goal p99 <= 5 us.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <vector>

#include "bodyfollow/bench/bench.hpp"
#include "bodyfollow/bench/harness.hpp"
#include "bodyfollow/core/controller.hpp"

namespace bodyfollow::bench {
namespace {

using namespace bodyfollow::core;

constexpr double kGoalP99Us = 5.0;
constexpr double kPeriod = 0.01;  // 100 Hz, the default control rate

struct ScriptedTick {
  OperatorInput input;
  Perception perception;
  bool corrupt_torso = false;
};

Quat look(double yaw, double elevation) {
  // Rz(yaw) * Ry(-elevation) as a quaternion.
  const double cy = std::cos(0.5 * yaw), sy = std::sin(0.5 * yaw);
  const double cp = std::cos(-0.5 * elevation), sp = std::sin(-0.5 * elevation);
  return {cy * cp, -sy * sp, cy * sp, sy * cp};
}

std::vector<ScriptedTick> make_session(std::size_t ticks, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> jitter(0.0, 0.002);
  std::vector<ScriptedTick> session(ticks);
  for (std::size_t k = 0; k < ticks; ++k) {
    const double s = static_cast<double>(k) * kPeriod;
    ScriptedTick& tick = session[k];
    OperatorInput& in = tick.input;
    in.headset.tracked = unit(rng) > 0.001;
    in.headset.R_O_H = look(1.0 * std::sin(2.0 * std::numbers::pi * s / 12.0) + jitter(rng),
                            0.52 + 0.7 * std::sin(2.0 * std::numbers::pi * s / 9.0) + jitter(rng));
    for (std::size_t i = 0; i < kSideCount; ++i) {
      HandController& h = in.hands[i];
      const double phase = static_cast<double>(i) * 1.7;
      h.tracked = unit(rng) > 0.002;
      h.X_O_C.p = {
          0.3 + 0.45 * std::sin(2.0 * std::numbers::pi * s / 7.0 + phase) + jitter(rng),
          (i == 0 ? 0.2 : -0.2) + 0.4 * std::sin(2.0 * std::numbers::pi * s / 11.0 + phase),
          1.0 + 0.35 * std::sin(2.0 * std::numbers::pi * s / 5.0 + phase)};
      const double roll = 0.3 * std::sin(2.0 * std::numbers::pi * s / 4.0 + phase);
      h.X_O_C.q = {std::cos(0.5 * roll), std::sin(0.5 * roll), 0.0, 0.0};
      // Buttons held for a few ticks, pressed every few seconds.
      h.grip = (k + 37 * i) % 400 < 5;
      h.menu = (k + 91 * i) % 3000 < 5;
      h.trigger = (k + 13 * i) % 250 < 4;
      const bool pad = (k / 50 + i) % 4 == 0;
      h.touchpad = {pad ? 2.0 * unit(rng) - 1.0 : 0.0, pad ? 2.0 * unit(rng) - 1.0 : 0.0, pad};
    }
    tick.perception.base_mode = (k / 2000) % 2 == 0 ? BaseSpeedMode::fast : BaseSpeedMode::slow;
    tick.perception.blocked.forward = (k / 700) % 5 == 0;
    tick.perception.blocked.torso_down = (k / 900) % 7 == 0;
    tick.corrupt_torso = unit(rng) < 0.001;
  }
  return session;
}

RobotState home_robot() {
  RobotState robot;
  robot.torso = 0.15;
  for (std::size_t i = 0; i < kSideCount; ++i) {
    robot.arms[i].q = ArmConfig{}.home;
    robot.arms[i].X_B_EE.p = {0.174, i == 0 ? 0.221 : -0.218, 0.691};
  }
  return robot;
}

struct Figures {
  double median_us = 0.0;
  double p99_us = 0.0;
  double p999_us = 0.0;
  double max_us = 0.0;
  double rejected_share = 0.0;
  // How often each channel moved, and an arm was active: the session exercises the rules.
  double translating_share = 0.0;
  double rotating_share = 0.0;
  double torso_share = 0.0;
  double arm_active_share = 0.0;
};

Figures run(const ChannelModes& modes, const std::vector<ScriptedTick>& session,
            std::size_t warmup) {
  ControllerConfig config;
  config.modes = modes;
  Controller controller(config);
  RobotState robot = home_robot();
  std::vector<double> us;
  us.reserve(session.size());
  std::size_t rejected = 0;
  std::size_t translating = 0, rotating = 0, torso = 0, arm_active = 0;
  double checksum = 0.0;
  for (std::size_t k = 0; k < session.size(); ++k) {
    const ScriptedTick& tick = session[k];
    const double t = static_cast<double>(k) * kPeriod;
    robot.torso = tick.corrupt_torso ? std::numeric_limits<double>::quiet_NaN() : robot.torso;
    const auto t0 = std::chrono::steady_clock::now();
    const StepResult r = controller.step(tick.input, robot, tick.perception, t);
    const auto t1 = std::chrono::steady_clock::now();
    keep(r);
    checksum += r.commands.base.vx + r.commands.torso.velocity;
    if (k >= warmup) us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    rejected += r.status != StepStatus::ok;
    translating += r.commands.base.vx != 0.0 || r.commands.base.vy != 0.0;
    rotating += r.commands.base.wz != 0.0;
    torso += r.commands.torso.velocity != 0.0 || r.explanation.torso_terms.step != 0.0;
    arm_active +=
        r.commands.arms[0].mode == ArmMode::active || r.commands.arms[1].mode == ArmMode::active;
    // The robot follows ideally: the next measurement is what was commanded.
    if (r.status == StepStatus::ok) {
      robot.torso = r.commands.torso.position;
      robot.head_pan = r.commands.head.pan;
      robot.head_tilt = r.commands.head.tilt;
      for (std::size_t i = 0; i < kSideCount; ++i) {
        const ArmCommand& a = r.commands.arms[i];
        if (a.mode == ArmMode::active) robot.arms[i].X_B_EE = a.X_B_EE_target;
        if (a.mode == ArmMode::homing) robot.arms[i].q = a.q_home;
      }
    } else {
      robot.torso = controller.state().torso_target;
    }
  }
  keep(checksum);
  Figures f;
  f.median_us = median(us);
  f.p99_us = quantile(us, 0.99);
  f.p999_us = quantile(us, 0.999);
  f.max_us = quantile(us, 1.0);
  const auto share = [&](std::size_t n) {
    return static_cast<double>(n) / static_cast<double>(session.size());
  };
  f.rejected_share = share(rejected);
  f.translating_share = share(translating);
  f.rotating_share = share(rotating);
  f.torso_share = share(torso);
  f.arm_active_share = share(arm_active);
  return f;
}

// The cost of the two clock reads around each step, measured the same way.
double clock_overhead_median_us(std::size_t samples) {
  std::vector<double> us;
  us.reserve(samples);
  for (std::size_t i = 0; i < samples; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto t1 = std::chrono::steady_clock::now();
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  return median(us);
}

struct ControllerBenchOptions {
  std::size_t ticks = 200'000;
  unsigned seed = 1;
  bool json = false;
};

void run_controller_bench(const ControllerBenchOptions& o) {
  const std::vector<ScriptedTick> session = make_session(o.ticks, o.seed);
  const std::size_t warmup = std::min<std::size_t>(1000, o.ticks / 10);
  const struct {
    const char* name;
    ChannelModes modes;
  } sets[] = {{"coupled", all_channels(ChannelMode::coupled)},
              {"baseline", all_channels(ChannelMode::baseline)},
              {"both", all_channels(ChannelMode::both)}};
  nlohmann::json per_mode;
  Figures main_figures;
  for (const auto& set : sets) {
    const Figures f = run(set.modes, session, warmup);
    if (&set == &sets[0]) main_figures = f;
    per_mode[set.name] = {{"median_us", f.median_us},
                          {"p99_us", f.p99_us},
                          {"p999_us", f.p999_us},
                          {"max_us", f.max_us},
                          {"rejected_share", f.rejected_share},
                          {"translating_share", f.translating_share},
                          {"rotating_share", f.rotating_share},
                          {"torso_moving_share", f.torso_share},
                          {"arm_active_share", f.arm_active_share}};
  }
  const double clock_us = clock_overhead_median_us(o.ticks);
  const std::size_t timed = o.ticks - warmup;

  if (o.json) {
    const nlohmann::json out{{"median_us", main_figures.median_us},
                             {"p99_us", main_figures.p99_us},
                             {"goal_p99_us", kGoalP99Us},
                             {"ticks", timed},
                             {"clock_overhead_median_us", clock_us},
                             {"modes", per_mode}};
    std::printf("%s\n", out.dump(2).c_str());
    return;
  }
  std::printf(
      "controller step per tick (IK excluded), %zu timed ticks at 100 Hz session time, "
      "seed %u\n",
      timed, o.seed);
  std::printf("%-10s %10s %10s %10s %10s %9s %9s %9s %9s %9s\n", "modes", "median us", "p99 us",
              "p99.9 us", "max us", "rejected", "base xy", "base wz", "torso", "arm on");
  for (const auto& set : sets) {
    const nlohmann::json& f = per_mode[set.name];
    std::printf(
        "%-10s %10.3f %10.3f %10.3f %10.3f %8.2f%% %8.1f%% %8.1f%% %8.1f%% %8.1f%%\n", set.name,
        f["median_us"].get<double>(), f["p99_us"].get<double>(), f["p999_us"].get<double>(),
        f["max_us"].get<double>(), 100.0 * f["rejected_share"].get<double>(),
        100.0 * f["translating_share"].get<double>(), 100.0 * f["rotating_share"].get<double>(),
        100.0 * f["torso_moving_share"].get<double>(), 100.0 * f["arm_active_share"].get<double>());
  }
  std::printf(
      "clock read pair (included in each figure): median %.3f us; the last columns: "
      "share of ticks moving the base, rotating it, moving the torso, with an arm "
      "active\n",
      clock_us);
  std::printf("goal: p99 <= %.1f us (coupled): %s\n", kGoalP99Us,
              main_figures.p99_us <= kGoalP99Us ? "met" : "NOT met");
}

}  // namespace

void add_controller_bench(CLI::App& bench) {
  auto* cmd = bench.add_subcommand(
      "controller", "Controller::step per tick (IK excluded): median and p99, goal p99 <= 5 us");
  auto options = std::make_shared<ControllerBenchOptions>();
  cmd->add_option("--ticks", options->ticks, "Ticks in the generated session")
      ->capture_default_str()
      ->check(CLI::Range(1000, 100'000'000));
  cmd->add_option("--seed", options->seed, "Seed of the generated session")->capture_default_str();
  cmd->add_flag("--json", options->json,
                "Print JSON: {\"median_us\": .., \"p99_us\": .., ...} (coupled modes on top)");
  cmd->callback([options] { run_controller_bench(*options); });
}

}  // namespace bodyfollow::bench
