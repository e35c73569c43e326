// The three safety stages allocate nothing, with every rule firing (obstacles, furniture,
// stale input, singularities, malformed proposals).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "allocation_counter.hpp"
#include "safety_rig.hpp"

namespace bodyfollow::core::testing {
namespace {

TEST(SafetyStages, AllocateNothing) {
  SafetyRig rig(with_modes(all_channels(ChannelMode::both)));
  rig.world.has_fast_region = true;
  rig.world.fast_region = {{-0.5, -0.5}, {0.5, 0.5}};
  rig.furniture = {{{0.9, 0.0}, {0.6, 1.2}, 0.0, 0.75, false, 0.02},
                   {{-0.05, 0.55}, {0.2, 0.2}, 0.0, 1.5, false, 0.02},
                   {{0.5, -0.8}, {0.4, 0.4}, 0.0, 0.4, true, 0.02}};
  for (int i = 0; i < 360; ++i) {
    const double a = 0.0174533 * i;
    rig.laser.push_back({0.6 * std::cos(a), 0.45 * std::sin(a)});
  }
  rig.laser.push_back({std::numeric_limits<double>::infinity(), 0.0});
  std::size_t allocations = 0;
  for (int k = 0; k < 2000; ++k) {
    const double s = 0.01 * k;
    rig.world.X_W_B = {0.6 * std::sin(0.3 * s), 0.2 * std::cos(0.2 * s), 0.5 * std::sin(s)};
    rig.world.arms[1].p_B_EE = {0.5 + 0.1 * std::sin(s), -0.2, 0.7 + 0.1 * std::cos(s)};
    rig.world.arms[0].condition = 10.0 + 25.0 * (0.5 + 0.5 * std::sin(0.7 * s));
    rig.proposal.condition_at_target = {rig.world.arms[0].condition + std::sin(s), 5.0};
    rig.proposal.targets.position[port_joint::arm_left_first] = 2.0 * std::sin(s);
    rig.proposal.targets.position[port_joint::arm_right_first + 2] =
        k % 300 == 7 ? std::numeric_limits<double>::quiet_NaN() : std::cos(s);
    for (const Side side : kSides) {
      HandController& hand = rig.hand(side);
      hand.X_O_C.p = {0.3 + 0.3 * std::sin(s), 0.2 * std::cos(s), 1.0 + 0.3 * std::sin(s)};
      hand.grip = k % 200 == 1;
      hand.touchpad = {std::sin(1.3 * s), std::cos(0.9 * s), k % 50 < 30};
    }
    rig.input_arrives = k % 400 < 350;
    rig.world.furniture = rig.furniture;
    rig.world.laser_points_B = rig.laser;
    bodyfollow::testing::AllocationScope scope;
    const SafetyRig::Tick tick = rig.step();
    allocations += scope.allocations();
    static_cast<void>(tick);
  }
  EXPECT_EQ(allocations, 0u);
}

}  // namespace
}  // namespace bodyfollow::core::testing
