// The simulated participant's choice of arm (participant.cpp, Step::activate), without the
// simulator: the participant only reads the view it is given, so a hand-made view is the
// real input here, not a double.
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "bodyfollow/eval/participant.hpp"

namespace bodyfollow::eval {
namespace {

ObjectTask dead_ahead() {
  ObjectTask task;
  task.object = "bottle";
  task.p_W_start = {0.72, 0.0, 0.45};
  task.height = 0.2;
  task.support = {0.65, -0.4, 1.05, 0.4};
  task.place_area = {0.65, -0.4, 1.05, 0.4};
  task.target.name = "shelf_upper";
  task.target.center = {0.85, 0.0, 1.0};
  task.target.size = {0.4, 0.8, 0.3};
  return task;
}

// An object straight ahead of the robot, and a base that settles by a few micrometres either
// way between ticks (as the simulated omni base does): the participant must keep the arm it
// chose, so the grip it presses and the controller it then moves belong to the same arm.
// Before the fix the side was chosen again every tick: the grip latched one arm and the hand
// drove the other.
TEST(ParticipantSide, AnObjectDeadAheadKeepsTheArmChosenAtTheGrip) {
  const ParticipantProfile profile = sample_participant_profile(3);
  SimulatedParticipant participant({dead_ahead()}, "coupled", profile, core::ControllerConfig{},
                                   0.01, 3);
  const std::array<sim::Vec3, 1> centres{sim::Vec3{0.72, 0.0, 0.55}};
  const std::array<std::uint8_t, 1> placed{0};
  std::array<int, core::kSideCount> grip_edges{};
  std::array<bool, core::kSideCount> grip_was{};
  std::vector<core::Side> sides;
  for (int k = 0; k < 300; ++k) {
    ParticipantView view;
    view.t = 0.01 * k;
    view.robot.torso = 0.15;
    view.robot.odometry.y = (k % 2 == 0 ? 1.0 : -1.0) * 2e-6;
    view.object_centres = centres;
    view.placed = placed;
    const ParticipantAction& action = participant.act(view);
    for (const core::Side side : core::kSides) {
      const bool grip = action.input.hands[core::index(side)].grip;
      if (grip && !grip_was[core::index(side)]) ++grip_edges[core::index(side)];
      grip_was[core::index(side)] = grip;
    }
    sides.push_back(participant.hand());
  }
  // One grip, on one controller, and the operating hand is that controller's from then on.
  ASSERT_EQ(grip_edges[0] + grip_edges[1], 1);
  const core::Side gripped = grip_edges[0] == 1 ? core::Side::left : core::Side::right;
  EXPECT_EQ(sides.back(), gripped);
  for (std::size_t k = sides.size() / 2; k < sides.size(); ++k) EXPECT_EQ(sides[k], gripped);
}

}  // namespace
}  // namespace bodyfollow::eval
