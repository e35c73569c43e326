// Malformed operator input through the whole pipeline (gate -> controller -> filter ->
// limit): NaN, Inf and non-unit quaternions are rejected by the controller's input check
// (StepStatus), the tick is a safe hold, and every output stays finite and still.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "safety_rig.hpp"

namespace bodyfollow::core::testing {
namespace {

bool all_finite(const Commands& c) {
  const auto ok = [](double x) { return std::isfinite(x); };
  bool good = ok(c.head.pan) && ok(c.head.tilt) && ok(c.torso.position) && ok(c.torso.velocity) &&
              ok(c.base.vx) && ok(c.base.vy) && ok(c.base.wz);
  for (const ArmCommand& a : c.arms) {
    const Pose& X = a.X_B_EE_target;
    good = good && ok(X.p.x) && ok(X.p.y) && ok(X.p.z) && ok(X.q.w) && ok(X.q.x) && ok(X.q.y) &&
           ok(X.q.z);
  }
  return good;
}

struct Corruption {
  const char* name;
  void (*apply)(SafetyRig&);
  StepStatus expected;
};

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

const Corruption kCorruptions[] = {
    {"hand position NaN", [](SafetyRig& r) { r.hand(Side::right).X_O_C.p.x = kNaN; },
     StepStatus::rejected_non_finite},
    {"hand position Inf", [](SafetyRig& r) { r.hand(Side::left).X_O_C.p.z = kInf; },
     StepStatus::rejected_non_finite},
    {"headset quaternion not unit",
     [](SafetyRig& r) {
       r.input.headset.R_O_H = {0.9, 0.0, 0.0, 0.0};
     },
     StepStatus::rejected_non_unit_quaternion},
    {"hand quaternion zero",
     [](SafetyRig& r) {
       r.hand(Side::right).X_O_C.q = {0, 0, 0, 0};
     },
     StepStatus::rejected_non_unit_quaternion},
    {"touchpad NaN", [](SafetyRig& r) { r.hand(Side::left).touchpad.x = kNaN; },
     StepStatus::rejected_non_finite},
};

TEST(SafetyInputRejection, MalformedInputIsASafeHoldThroughThePipeline) {
  for (const Corruption& corruption : kCorruptions) {
    SafetyRig rig(with_modes(all_channels(ChannelMode::both)));
    rig.hand(Side::left).touchpad = {0.0, 1.0, true};
    rig.activate(Side::right);
    const SafetyRig::Tick good = rig.step();
    corruption.apply(rig);
    const SafetyRig::Tick k = rig.step();
    EXPECT_EQ(k.controller.status, corruption.expected) << corruption.name;
    EXPECT_EQ(k.commands.base, BaseTwist{}) << corruption.name;
    EXPECT_EQ(k.commands.torso.velocity, 0.0) << corruption.name;
    EXPECT_EQ(k.commands.arms[1].X_B_EE_target, good.commands.arms[1].X_B_EE_target)
        << corruption.name;
    EXPECT_TRUE(all_finite(k.commands)) << corruption.name;
    for (const double q : k.joints.targets.position) EXPECT_TRUE(std::isfinite(q));
  }
}

// A hand that is not tracked may carry garbage (XR runtimes leave it there): not rejected,
// not used.
TEST(SafetyInputRejection, UntrackedGarbageIsIgnored) {
  SafetyRig rig;
  rig.hand(Side::left).tracked = false;
  rig.hand(Side::left).X_O_C.p.x = kNaN;
  const SafetyRig::Tick k = rig.step();
  EXPECT_EQ(k.controller.status, StepStatus::ok);
  EXPECT_TRUE(all_finite(k.commands));
}

// Stale input carrying NaN: the gate withdraws the poses (untracked) but leaves touchpads
// released, so the controller does not even see the NaN.
TEST(SafetyInputRejection, StaleGarbageNeverReachesTheController) {
  SafetyRig rig;
  static_cast<void>(rig.step());
  rig.input_arrives = false;
  rig.t += 1.0;
  rig.hand(Side::right).X_O_C.p.y = kNaN;
  rig.hand(Side::right).touchpad.y = kNaN;
  const SafetyRig::Tick k = rig.step();
  EXPECT_EQ(k.controller.status, StepStatus::ok);
  EXPECT_TRUE(all_finite(k.commands));
}

}  // namespace
}  // namespace bodyfollow::core::testing
