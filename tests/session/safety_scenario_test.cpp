// The safety layer in the session loop on the MuJoCo robot (issue 7, "Must show"): real
// physics, the simulated lasers, FK from the measured joints. Each scenario has an unguarded
// control case (the same drive through Session::tick without the safety layer) that shows
// the scenario can fail. Figures are printed for docs/safety.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>

#include "allocation_counter.hpp"
#include "safety_scenario_rig.hpp"

namespace bodyfollow::session {
namespace {

using testing::drive;
using testing::GuardedRig;
using testing::kEverywhere;

constexpr double kHalfLength = 0.3585;  // the base footprint box (safety.base.half_length)

struct DriveResult {
  int contacts = 0;
  double clearance = 0.0;      // m, footprint edge to the obstacle face along x, at the end
  double min_clearance = 1e9;  // m, over the run
  double peak_speed = 0.0;     // m/s measured
  double laser_clearance = 0.0;
};

// Drives along x (sign +1 forward) for `seconds` toward a face at x = face, the robot facing +x.
DriveResult drive_at(GuardedRig& rig, double sign, double face, double seconds, bool guard,
                     core::BaseSpeedMode mode) {
  DriveResult r;
  const core::OperatorInput input = drive(sign);
  const long ticks = std::lround(seconds / rig.loop->period());
  for (long k = 0; k < ticks; ++k) {
    const SessionTick& tick = guard ? rig.guarded(input) : rig.unguarded(input, mode);
    if (guard) {
      EXPECT_EQ(tick.safety.speed.mode, mode) << "tick " << k;
      r.laser_clearance = tick.safety.base.nearest_clearance;
    }
    const double x = tick.robot.odometry.x;
    const double clearance = sign > 0 ? face - (x + kHalfLength) : (x - kHalfLength) - face;
    r.min_clearance = std::min(r.min_clearance, clearance);
    r.clearance = clearance;
    r.peak_speed = std::max(r.peak_speed, std::abs(tick.robot.odometry.vx));
    r.contacts += rig.furniture_contacts();
  }
  return r;
}

struct Scenario {
  const char* name;
  const char* scene;
  std::array<double, 3> start;
  double sign;  // +1 forward, -1 backward
  double face;  // x of the obstacle face
  bool fast;
  double seconds;  // long enough for the unguarded drive to reach the obstacle
};

void run_scenario(const Scenario& s) {
  const core::BaseSpeedMode mode = s.fast ? core::BaseSpeedMode::fast : core::BaseSpeedMode::slow;
  {
    GuardedRig rig(s.scene, s.start);
    if (s.fast) rig.world->set_fast_region(kEverywhere);
    const DriveResult r = drive_at(rig, s.sign, s.face, s.seconds, true, mode);
    std::printf(
        "[scenario] %s guarded: peak %.3f m/s, end clearance %.4f m (min %.4f, laser %.4f), "
        "contacts %d\n",
        s.name, r.peak_speed, r.clearance, r.min_clearance, r.laser_clearance, r.contacts);
    EXPECT_EQ(r.contacts, 0);
    EXPECT_GT(r.min_clearance, 0.0);
    EXPECT_GT(r.peak_speed, 0.02);  // it did drive (baseline: slow 0.03, fast 0.1 m/s)
    // It got near (within the slow distance), stopped, and not much inside the stop distance.
    EXPECT_LT(r.clearance, 0.5);
  }
  {
    GuardedRig rig(s.scene, s.start);  // control: the same drive without the safety layer
    const DriveResult r = drive_at(rig, s.sign, s.face, s.seconds, false, mode);
    std::printf("[scenario] %s unguarded: peak %.3f m/s, min clearance %.4f m, contacts %d\n",
                s.name, r.peak_speed, r.min_clearance, r.contacts);
    EXPECT_GT(r.contacts, 0) << "the control drive should hit the obstacle";
  }
}

// cleaning: a wall from x = -1.40 to -1.30 behind the robot (at y = -0.6, beside the wall
// organizer, which overhangs at 0.9 .. 1.05 m where the lasers cannot see it); training:
// table_high's front face at x = 0.55 over y 0.15 .. 0.75.
TEST(SafetyScenario, BackingIntoAWallInSlowModeStopsBeforeContact) {
  run_scenario({"wall slow", "cleaning", {-0.35, -0.6, 0.0}, -1.0, -1.30, false, 30.0});
}
TEST(SafetyScenario, BackingIntoAWallInFastModeStopsBeforeContact) {
  run_scenario({"wall fast", "cleaning", {0.0, -0.6, 0.0}, -1.0, -1.30, true, 15.0});
}
TEST(SafetyScenario, DrivingAtATableInSlowModeStopsBeforeContact) {
  run_scenario({"table slow", "training", {-0.4, 0.45, 0.0}, 1.0, 0.55, false, 30.0});
}
TEST(SafetyScenario, DrivingAtATableInFastModeStopsBeforeContact) {
  run_scenario({"table fast", "training", {-0.6, 0.45, 0.0}, 1.0, 0.55, true, 15.0});
}

// A scene's fast region reaches the safety layer through the world builder: with the open
// middle of the cleaning scene as its region, the base runs fast there and slow beside the
// shelf (docs/simulation.md, "Fast region"; the shipped scene has none).
TEST(SafetyScenario, ASceneFastRegionIsFastInsideAndSlowOutside) {
  for (const auto& [start, fast] : {std::pair{std::array<double, 3>{-0.2, -0.07, 0.0}, true},
                                    std::pair{std::array<double, 3>{0.0, -0.6, 0.0}, false}}) {
    GuardedRig rig("cleaning", start);
    sim::SceneDescription scene = rig.scene;
    scene.fast_region = sim::FloorRegion{{-0.2, -0.07}, {0.4, 0.66}};
    rig.world = std::make_unique<sim::SafetyWorldBuilder>(scene, rig.model, *rig.robot);
    ASSERT_TRUE(rig.world->world().has_fast_region);
    SessionTick tick;
    for (int k = 0; k < 10; ++k) tick = rig.guarded(drive(0.0));
    ASSERT_TRUE(tick.safety_applied);
    EXPECT_EQ(tick.safety.speed.mode, fast ? core::BaseSpeedMode::fast : core::BaseSpeedMode::slow)
        << "base at " << start[0] << ", " << start[1];
  }
}

// The operator input stops arriving while the base drives in the open: the commanded twist
// is zero from the first tick the input is older than the timeout (0.1 s), and the base then
// brakes to a stop.
TEST(SafetyScenario, TheBaseStopsWhenTheOperatorInputStopsArriving) {
  GuardedRig rig("training", {-1.5, -1.5, 3.14159265358979});
  rig.world->set_fast_region(kEverywhere);
  const core::OperatorInput input = drive(1.0);
  double arrival = 0.0;
  for (int k = 0; k < 150; ++k) {
    arrival = rig.loop->time();
    (void)rig.guarded(input, arrival);
  }
  const double speed_before = std::abs(rig.loop->last().robot.odometry.vx);
  EXPECT_GT(speed_before, 0.05);
  const double timeout = rig.config.safety.watchdog.timeout;
  double first_zero = -1.0, stopped_at = -1.0;
  for (int k = 0; k < 200; ++k) {
    const SessionTick& tick = rig.guarded(input, arrival);  // the same input, no new arrival
    const double age = tick.t - arrival;
    const bool zero =
        tick.sent.twist.vx == 0.0 && tick.sent.twist.vy == 0.0 && tick.sent.twist.wz == 0.0;
    if (age > timeout + 1e-9) {
      EXPECT_TRUE(zero) << "age " << age;
    }
    if (zero && first_zero < 0.0) first_zero = age;
    const auto& odo = tick.robot.odometry;
    if (stopped_at < 0.0 && first_zero >= 0.0 && std::hypot(odo.vx, odo.vy) < 0.01)
      stopped_at = age;
  }
  std::printf(
      "[scenario] watchdog: speed %.3f m/s; twist zeroed at input age %.3f s; measured "
      "speed < 0.01 m/s at age %.3f s\n",
      speed_before, first_zero, stopped_at);
  ASSERT_GE(first_zero, 0.0);
  EXPECT_LE(first_zero, timeout + rig.loop->period() + 1e-9);
  EXPECT_GT(first_zero, timeout - rig.loop->period());  // not before the timeout either
  EXPECT_GE(stopped_at, 0.0);
}

// The guarded tick (world update included) allocates nothing once the buffers are sized.
TEST(SafetyScenario, AGuardedTickAllocatesNothing) {
  GuardedRig rig("training", {0.0, 0.0, 0.0});
  core::OperatorInput input = drive(1.0);
  for (int k = 0; k < 20; ++k) (void)rig.guarded(input);
  bodyfollow::testing::AllocationScope scope;
  for (int k = 0; k < 50; ++k) (void)rig.guarded(input);
  EXPECT_EQ(scope.allocations(), 0u);
}

}  // namespace
}  // namespace bodyfollow::session
