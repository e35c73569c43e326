// The step allocates nothing: a varied session (every rule firing, presses, rejections).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "allocation_counter.hpp"
#include "bodyfollow/core/names.hpp"
#include "controller_rig.hpp"

namespace bodyfollow::core::testing {
namespace {

TEST(Step, AllocatesNothing) {
  for (const ChannelMode mode : {ChannelMode::baseline, ChannelMode::coupled, ChannelMode::both}) {
    Rig rig(with_modes(all_channels(mode)));
    std::size_t allocations = 0;
    for (int k = 0; k < 2000; ++k) {
      const double s = 0.01 * k;
      rig.look_at(1.2 * std::sin(0.7 * s), 0.6 * std::sin(0.5 * s));
      for (const Side side : kSides) {
        HandController& hand = rig.hand(side);
        hand.X_O_C.p = {0.3 + 0.5 * std::sin(s), 0.4 * std::cos(0.3 * s), 1.0 + 0.4 * std::sin(s)};
        hand.grip = k % 300 == 1;
        hand.menu = k % 700 == 5;
        hand.trigger = k % 90 == 3;
        hand.touchpad = {std::sin(1.3 * s), std::cos(0.9 * s), k % 50 < 20};
        hand.tracked = k % 400 != 7;
      }
      rig.arm(Side::left).X_B_EE.p = {0.2 + 0.5 * std::sin(s), 0.2, 0.7};
      rig.perception.base_mode = k % 200 < 100 ? BaseSpeedMode::fast : BaseSpeedMode::slow;
      if (k % 500 == 9) rig.robot.torso = std::numeric_limits<double>::quiet_NaN();
      bodyfollow::testing::AllocationScope scope;
      const StepResult r = rig.tick();
      allocations += scope.allocations();
      static_cast<void>(r);
      rig.robot.torso = 0.15;
    }
    EXPECT_EQ(allocations, 0u) << to_string(mode);
  }
}

}  // namespace
}  // namespace bodyfollow::core::testing
