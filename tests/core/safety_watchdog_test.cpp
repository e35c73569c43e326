// Watchdog rule: stale operator input zeroes base and torso velocities in the same tick and
// holds the arms; resuming re-latches the clutch (no jump); only monotonic time is read.
#include <gtest/gtest.h>

#include "safety_rig.hpp"

namespace bodyfollow::core::testing {
namespace {

// Base driving forward on the left touchpad and the torso rising on eq. 2 (head tilted up).
SafetyRig driving_rig() {
  SafetyRig rig(with_modes(all_channels(ChannelMode::both)));
  rig.world.has_fast_region = true;
  rig.world.fast_region = {{-5, -5}, {5, 5}};
  rig.hand(Side::left).touchpad = {0.0, 1.0, true};
  rig.head_to(0.0, 0.6);
  return rig;
}

TEST(SafetyWatchdog, FreshInputDrivesTheBase) {
  SafetyRig rig = driving_rig();
  SafetyRig::Tick k;
  for (int i = 0; i < 5; ++i) k = rig.step();
  EXPECT_EQ(k.report.watchdog.state, WatchdogState::fresh);
  EXPECT_GT(k.commands.base.vx, 0.0);
  EXPECT_FALSE(k.report.alerts.input_stale);
}

TEST(SafetyWatchdog, StaleInputZeroesBaseAndTorsoInTheFirstStaleTick) {
  SafetyRig rig = driving_rig();
  for (int i = 0; i < 5; ++i) static_cast<void>(rig.step());
  rig.input_arrives = false;
  const double last = rig.timing.last_arrival;
  SafetyRig::Tick k;
  // Still fresh up to the timeout (0.1 s), stale in the first tick past it.
  while (rig.t - last <= SafetyConfig{}.watchdog.timeout + 1e-12) {
    k = rig.step();
    EXPECT_EQ(k.report.watchdog.state, WatchdogState::fresh);
  }
  k = rig.step();
  EXPECT_EQ(k.report.watchdog.state, WatchdogState::stale);
  EXPECT_TRUE(k.report.watchdog.tripped);
  EXPECT_TRUE(k.report.alerts.input_stale);
  EXPECT_EQ(k.commands.base, BaseTwist{});
  EXPECT_EQ(k.commands.torso.velocity, 0.0);
  EXPECT_TRUE(k.report.base.zeroed_watchdog);
  EXPECT_TRUE(k.report.torso.held);
  EXPECT_FALSE(k.report.alerts.base_obstacle);  // no obstacle: not shown red while held
  // The controller itself saw no device and every motion blocked.
  EXPECT_FALSE(k.gated.input.hands[0].tracked);
  EXPECT_FALSE(k.gated.input.headset.tracked);
  EXPECT_TRUE(k.gated.perception.blocked.forward);
  EXPECT_EQ(k.controller.commands.base, BaseTwist{});
}

TEST(SafetyWatchdog, StaleInputHoldsTheArmsExactly) {
  SafetyRig rig = driving_rig();
  rig.activate(Side::right);
  SafetyRig::Tick k = rig.step();
  ASSERT_EQ(k.commands.arms[1].mode, ArmMode::active);
  const Pose held = k.commands.arms[1].X_B_EE_target;
  const PortJointArray q_held = k.joints.targets.position;
  rig.input_arrives = false;
  rig.t += 0.2;
  // The hand moves and IK proposes new joints: nothing of it is used.
  rig.hand(Side::right).X_O_C.p.x += 0.3;
  rig.proposal.targets.position[port_joint::arm_right_first] += 0.05;
  k = rig.step();
  EXPECT_EQ(k.report.arms[1].hold, ArmHold::watchdog);
  EXPECT_EQ(k.commands.arms[1].mode, ArmMode::paused);
  EXPECT_EQ(k.commands.arms[1].X_B_EE_target, held);
  EXPECT_EQ(k.joints.targets.position, q_held);
}

TEST(SafetyWatchdog, ResumingReLatchesTheClutchWithoutAJump) {
  SafetyRig rig = driving_rig();
  rig.activate(Side::right);
  static_cast<void>(rig.step());
  rig.input_arrives = false;
  rig.t += 0.3;
  static_cast<void>(rig.step());  // stale
  // While the input was away the operator's hand moved 0.4 m; the robot's EE is where it was.
  rig.hand(Side::right).X_O_C.p.x += 0.4;
  rig.input_arrives = true;
  const SafetyRig::Tick k = rig.step();
  EXPECT_TRUE(k.report.watchdog.resumed);
  EXPECT_EQ(k.controller.explanation.arms[1].transition, ArmTransition::tracking_regained);
  EXPECT_EQ(k.commands.arms[1].mode, ArmMode::active);
  EXPECT_EQ(k.commands.arms[1].X_B_EE_target.p, rig.world.arms[1].p_B_EE);
  // From there the arm follows the hand's motion after the resume only.
  rig.hand(Side::right).X_O_C.p.x += 0.01;
  const SafetyRig::Tick next = rig.step();
  EXPECT_NEAR(next.commands.arms[1].X_B_EE_target.p.x, rig.world.arms[1].p_B_EE.x + 0.01, 1e-12);
}

TEST(SafetyWatchdog, TrackingLostHoldsThatArm) {
  SafetyRig rig = driving_rig();
  rig.activate(Side::left);
  rig.hand(Side::left).X_O_C.p.x += 0.02;
  const Pose before = rig.step().commands.arms[0].X_B_EE_target;
  rig.hand(Side::left).tracked = false;
  rig.hand(Side::left).X_O_C.p.x += 0.5;
  const SafetyRig::Tick k = rig.step();
  EXPECT_EQ(k.controller.explanation.arms[0].rule, Rule::tracking_lost);
  EXPECT_EQ(k.commands.arms[0].X_B_EE_target, before);
}

TEST(SafetyWatchdog, EqualTimestampsAreFresh) {
  SafetyRig rig = driving_rig();
  rig.timing = {true, 3.0, 3.0};
  SafetyReport report;
  static_cast<void>(rig.safety.gate(rig.world, rig.input, rig.timing, report));
  EXPECT_EQ(report.watchdog.state, WatchdogState::fresh);
  EXPECT_EQ(report.watchdog.age, 0.0);
}

TEST(SafetyWatchdog, ExactlyAtTheTimeoutIsFreshJustPastIsStale) {
  SafetyRig rig = driving_rig();
  SafetyReport report;
  rig.timing = {true, 10.0, 10.0 + SafetyConfig{}.watchdog.timeout};
  static_cast<void>(rig.safety.gate(rig.world, rig.input, rig.timing, report));
  EXPECT_EQ(report.watchdog.state, WatchdogState::fresh);
  rig.timing.now += 1e-9;
  static_cast<void>(rig.safety.gate(rig.world, rig.input, rig.timing, report));
  EXPECT_EQ(report.watchdog.state, WatchdogState::stale);
}

TEST(SafetyWatchdog, NothingReceivedYetIsNotFresh) {
  SafetyRig rig = driving_rig();
  SafetyReport report;
  rig.timing = {false, 0.0, 1.0};
  const GateResult g = rig.safety.gate(rig.world, rig.input, rig.timing, report);
  EXPECT_EQ(report.watchdog.state, WatchdogState::never_received);
  EXPECT_FALSE(g.input.hands[1].tracked);
}

// Arrival later than now (two clocks mixed up) or non-finite times: treated as not fresh.
TEST(SafetyWatchdog, InconsistentTimesAreNotFresh) {
  SafetyRig rig = driving_rig();
  SafetyReport report;
  for (const InputTiming timing : {InputTiming{true, 2.0, 1.0}, InputTiming{true, NAN, 1.0},
                                   InputTiming{true, 1.0, INFINITY}}) {
    static_cast<void>(rig.safety.gate(rig.world, rig.input, timing, report));
    EXPECT_EQ(report.watchdog.state, WatchdogState::bad_time);
  }
}

// The watchdog reads only the monotonic times it is given. A wall-clock step changes
// neither of them (the edge stamps arrivals with steady_clock), so the test is that the
// verdict depends on now - last_arrival alone: the same age at any origin, including the
// large and negative origins a wall clock would produce, gives the same state.
TEST(SafetyWatchdog, OnlyTheAgeMattersNotTheClockOrigin) {
  SafetyRig rig = driving_rig();
  SafetyReport report;
  for (const double origin : {0.0, -1e6, 1.7e9, 4e9}) {
    for (const double age : {0.0, 0.05, 0.25}) {
      rig.timing = {true, origin, origin + age};
      static_cast<void>(rig.safety.gate(rig.world, rig.input, rig.timing, report));
      EXPECT_EQ(report.watchdog.state, age <= 0.1 ? WatchdogState::fresh : WatchdogState::stale)
          << origin << " " << age;
    }
  }
}

}  // namespace
}  // namespace bodyfollow::core::testing
