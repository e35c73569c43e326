// Base rules: speed mode by the scene's fast region, damping of the velocity component
// toward laser obstacles (other directions free), caps, and the world-validity hold.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "safety_rig.hpp"

namespace bodyfollow::core::testing {
namespace {

const BaseSafetyConfig kBase{};

// The base filter alone: one tick with `laser` points and the twist `v` from the controller.
struct BaseCase {
  SafetyRig rig;
  SafetyReport report;
  BaseTwist run(const BaseTwist& v) {
    rig.world.laser_points_B = rig.laser;
    rig.timing = {true, 1.0, 1.0};
    static_cast<void>(rig.safety.gate(rig.world, rig.input, rig.timing, report));
    Commands c;
    c.base = v;
    return rig.safety.filter(rig.world, c, report).base;
  }
};

// A wall in front at clearance d from the footprint's front face (a row of points).
std::vector<PlanarPoint> wall_ahead(double d) {
  std::vector<PlanarPoint> points;
  for (int i = -10; i <= 10; ++i) points.push_back({kBase.half_length + d, 0.05 * i});
  return points;
}

TEST(SafetySpeedMode, FastInsideTheRegionSlowOutsideWithHysteresis) {
  SafetyRig rig;
  rig.world.has_fast_region = true;
  rig.world.fast_region = {{-1.0, -1.0}, {1.0, 1.0}};
  SafetyReport report;
  const auto mode_at = [&](double x) {
    rig.world.X_W_B.x = x;
    return rig.safety.gate(rig.world, rig.input, {true, 0, 0}, report).perception.base_mode;
  };
  EXPECT_EQ(mode_at(0.0), BaseSpeedMode::fast);
  EXPECT_EQ(mode_at(0.98), BaseSpeedMode::fast);  // still inside
  EXPECT_EQ(mode_at(1.02), BaseSpeedMode::slow);  // left the region
  EXPECT_TRUE(report.alerts.slow_mode);
  EXPECT_EQ(mode_at(0.98), BaseSpeedMode::slow);  // inside by 2 cm < hysteresis 5 cm
  EXPECT_EQ(mode_at(0.90), BaseSpeedMode::fast);  // inside by 10 cm
  EXPECT_NEAR(report.speed.inside_by, 0.10, 1e-12);
}

TEST(SafetySpeedMode, SlowWithoutARegionUnlessConfigured) {
  SafetyReport report;
  SafetyRig slow;
  EXPECT_EQ(slow.safety.gate(slow.world, slow.input, {true, 0, 0}, report).perception.base_mode,
            BaseSpeedMode::slow);
  SafetyConfig config;
  config.speed_mode.fast_without_region = true;
  SafetyRig fast({}, config);
  EXPECT_EQ(fast.safety.gate(fast.world, fast.input, {true, 0, 0}, report).perception.base_mode,
            BaseSpeedMode::fast);
}

TEST(SafetyBaseDamping, FarObstacleLeavesTheTwistAlone) {
  BaseCase c;
  c.rig.laser = wall_ahead(1.0);
  const BaseTwist v{0.1, 0.05, 0.2};
  EXPECT_EQ(c.run(v), v);
  EXPECT_FALSE(c.report.base.damped);
  EXPECT_NEAR(c.report.base.nearest_clearance, 1.0, 1e-12);
}

TEST(SafetyBaseDamping, ForwardComponentScalesLinearlyBetweenSlowAndStop) {
  for (const double d : {0.45, 0.325, 0.2}) {
    BaseCase c;
    c.rig.laser = {{kBase.half_length + d, 0.0}};  // straight ahead of the face centre
    const BaseTwist out = c.run({0.1, 0.0, 0.0});
    const double share = (d - kBase.stop_distance) / (kBase.slow_distance - kBase.stop_distance);
    EXPECT_NEAR(out.vx, 0.1 * share, 1e-12) << d;
    EXPECT_TRUE(c.report.base.damped);
  }
}

TEST(SafetyBaseDamping, NoMotionTowardAWallInsideTheStopDistanceOthersFree) {
  BaseCase c;
  c.rig.laser = wall_ahead(0.1);
  const BaseTwist out = c.run({0.1, 0.08, 0.0});
  EXPECT_EQ(out.vx, 0.0);
  EXPECT_NEAR(out.vy, 0.08, 1e-12);  // sideways along the wall stays free
  EXPECT_TRUE(c.report.base.stopped);
  EXPECT_TRUE(c.report.alerts.base_obstacle);
  const BaseTwist back = c.run({-0.1, 0.0, 0.0});
  EXPECT_EQ(back.vx, -0.1);  // moving away stays free
}

TEST(SafetyBaseDamping, RotationSweepingACornerIntoAnObstacleIsStopped) {
  BaseCase c;
  // A point 5 cm to the left of the footprint's left side, near its front end: turning left
  // (+wz) moves that part of the side, at x > 0, toward +y, into the point.
  c.rig.laser = {{kBase.half_length - 0.01, kBase.half_width + 0.05}};
  EXPECT_EQ(c.run({0.0, 0.0, 0.3}).wz, 0.0);
  EXPECT_EQ(c.run({0.0, 0.0, -0.3}).wz, -0.3);
}

TEST(SafetyBaseDamping, CornerBetweenTwoWallsAllowsOnlyMotionAwayFromBoth) {
  BaseCase c;
  c.rig.laser = {{kBase.half_length + 0.05, 0.0}, {0.0, kBase.half_width + 0.05}};
  const BaseTwist out = c.run({0.1, 0.1, 0.0});
  EXPECT_LE(out.vx, 0.0);
  EXPECT_LE(out.vy, 0.0);
  const BaseTwist away = c.run({-0.1, -0.05, 0.0});
  EXPECT_EQ(away.vx, -0.1);
  EXPECT_EQ(away.vy, -0.05);
}

TEST(SafetyBaseDamping, NonFiniteAndSelfPointsAreIgnored) {
  BaseCase c;
  const double inf = std::numeric_limits<double>::infinity();
  c.rig.laser = {{inf, 0.0}, {std::nan(""), 1.0}, {0.1, 0.1}};
  EXPECT_EQ(c.run({0.1, 0.0, 0.0}).vx, 0.1);
  EXPECT_EQ(c.report.base.points_ignored, 3u);
  EXPECT_EQ(c.report.base.points_used, 0u);
}

TEST(SafetyBaseDamping, MoreNearPointsThanTheScratchHoldsStopsTheBase) {
  BaseCase c;
  for (std::size_t i = 0; i <= kMaxLaserCandidates; ++i) {
    c.rig.laser.push_back({kBase.half_length + 0.3, 0.0});
  }
  EXPECT_EQ(c.run({-0.1, 0.05, 0.2}), BaseTwist{});
  EXPECT_TRUE(c.report.base.fallback);
}

TEST(SafetyBaseDamping, SlidingAlongAWallAtTheSlowDistanceIsNotDamped) {
  BaseCase c;
  c.rig.laser = wall_ahead(0.3);
  const BaseTwist out = c.run({0.0, 0.1, 0.0});
  EXPECT_EQ(out.vy, 0.1);  // the wall's oblique points are shadowed by its nearest ones
}

// The shadowing search starts at each point's neighbours in the scan (for speed) but must find
// a nearer point of the same surface wherever the scan lists it: here the wall ahead comes
// farthest points first, with three points of a wall behind the base between each two of its
// points, so no point of the wall ahead has a nearer one of its own among its list neighbours.
TEST(SafetyBaseDamping, ShadowingDoesNotDependOnTheScanOrder) {
  BaseCase c;
  std::vector<PlanarPoint> ahead = wall_ahead(0.3);
  std::stable_sort(ahead.begin(), ahead.end(), [](const PlanarPoint& a, const PlanarPoint& b) {
    return std::abs(a.y) > std::abs(b.y);
  });
  int behind = 0;
  for (const PlanarPoint& p : ahead) {
    c.rig.laser.push_back(p);
    for (int k = 0; k < 3; ++k, ++behind) {
      c.rig.laser.push_back({-kBase.half_length - 0.45, -0.2 + 0.4 * behind / 62.0});
    }
  }
  EXPECT_EQ(c.run({0.0, 0.1, 0.0}).vy, 0.1);
  const double share = (0.3 - kBase.stop_distance) / (kBase.slow_distance - kBase.stop_distance);
  EXPECT_NEAR(c.run({0.1, 0.0, 0.0}).vx, 0.1 * share, 1e-12);
}

TEST(SafetyBaseDamping, SpeedsAreCappedAtTheBaseLimits) {
  BaseCase c;
  const BaseTwist out = c.run({5.0, -5.0, 9.0});
  EXPECT_EQ(out.vx, kBase.max_linear_speed);
  EXPECT_EQ(out.vy, -kBase.max_linear_speed);
  EXPECT_EQ(out.wz, kBase.max_angular_speed);
  EXPECT_TRUE(c.report.base.capped);
}

TEST(SafetyBaseDamping, InvalidWorldZeroesTheBaseAndHoldsEverything) {
  BaseCase c;
  c.rig.world.X_W_B.x = std::nan("");
  const BaseTwist out = c.run({0.1, 0.0, 0.1});
  EXPECT_EQ(out, BaseTwist{});
  EXPECT_FALSE(c.report.world_valid);
  EXPECT_TRUE(c.report.base.zeroed_world);
  EXPECT_EQ(c.report.arms[0].hold, ArmHold::world);
}

// Through the controller: a touchpad drive toward a wall slows and stops before the stop
// distance, with the base moving in a simple kinematic loop.
TEST(SafetyBaseDamping, DrivingAtAWallStopsBeforeTheStopDistance) {
  SafetyRig rig(with_modes(all_channels(ChannelMode::baseline)));
  rig.world.has_fast_region = true;
  rig.world.fast_region = {{-10, -10}, {10, 10}};
  rig.hand(Side::left).touchpad = {0.0, 1.0, true};
  double x = 0.0;           // base position along the wall normal
  const double wall = 1.0;  // wall at x = 1 m in W
  double v_first = 0.0;
  for (int i = 0; i < 3000; ++i) {
    rig.laser = {{wall - x, 0.0}};
    const SafetyRig::Tick k = rig.step();
    if (i == 5) v_first = k.commands.base.vx;
    x += k.commands.base.vx * rig.period;
  }
  EXPECT_GT(v_first, 0.0);
  const double clearance = wall - x - kBase.half_length;
  EXPECT_GE(clearance, kBase.stop_distance);
  EXPECT_LT(clearance, kBase.stop_distance + 0.01);  // it did get close
}

}  // namespace
}  // namespace bodyfollow::core::testing
