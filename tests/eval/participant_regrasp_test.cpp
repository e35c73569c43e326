// A grasp that misses (participant.cpp, Step::pull_back), without the simulator: the
// participant reads only the view it is given. The view here is a robot that does what the
// operator asks, exactly: the base stands where the participant drives it, and each arm's end
// effector is where the project's own controller (core::Controller: the clutch, Algorithm 1)
// puts its target, the torso fixed. The bottle either rises with the closed hand or stays
// where it stood (the fingers closed beside it).
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>

#include "bodyfollow/core/controller.hpp"
#include "bodyfollow/eval/participant.hpp"
#include "bodyfollow/eval/participant_body.hpp"

namespace bodyfollow::eval {
namespace {

// A bottle on a 0.72 m table ahead of the robot (its grasp height in the comfortable band at
// the torso's 0.15 m, so the torso does not move).
ObjectTask bottle_on_a_table() {
  ObjectTask task;
  task.object = "bottle";
  task.height = 0.2;
  task.p_W_start = {0.75, 0.2, 0.72};
  task.support = {0.7, -0.5, 1.3, 0.5};
  task.place_area = task.support;
  task.target.name = "table_top";
  task.target.center = {1.0, 0.0, 0.82};
  task.target.size = {0.6, 1.0, 0.2};
  task.p_W_place = {1.0, -0.2, 0.72};
  task.release_z = 0.72;
  return task;
}

struct GraspOutcome {
  int closes = 0;  // trigger presses that closed the hand
  bool stowed = false;
  std::string failure;
};

GraspOutcome grasp(bool bottle_rises) {
  const ParticipantProfile profile = sample_participant_profile(4);
  const ObjectTask task = bottle_on_a_table();
  SimulatedParticipant participant({task}, "baseline", profile, core::ControllerConfig{}, 0.01, 4);
  participant.set_furniture({Footprint{0.7, -0.5, 1.3, 0.5}});
  core::RobotState robot;
  robot.torso = 0.15;
  for (auto& arm : robot.arms) {
    arm.X_B_EE = {{0.2, 0.2, 0.7}, {1.0, 0.0, 0.0, 0.0}};
  }
  robot.arms[core::index(core::Side::right)].X_B_EE.p.y = -0.2;
  std::array<sim::Vec3, 1> centre{sim::Vec3{0.75, 0.2, 0.82}};
  const std::array<std::uint8_t, 1> placed{0};
  core::Controller controller{core::ControllerConfig{}};
  bool was_closed = false;
  double closed_at_z = 0.0;
  GraspOutcome out;
  for (int k = 0; k < 20000 && participant.failure().empty(); ++k) {
    ParticipantView view;
    view.t = 0.01 * k;
    view.robot = robot;
    view.object_centres = centre;
    view.placed = placed;
    const ParticipantAction& action = participant.act(view);
    if (participant.activity() == "stow") {
      out.stowed = true;
      break;
    }
    // The base: where the participant drives it (a stand, or a step toward one).
    if (participant.body().stand()) {
      const auto& stand = *participant.body().stand();
      robot.odometry = {.x = stand[0], .y = stand[1], .yaw = stand[2]};
    }
    controller.set_modes(action.modes);
    const core::StepResult step = controller.step(action.input, robot, core::Perception{}, view.t);
    for (const core::Side side : core::kSides) {
      const core::ArmCommand& arm = step.commands.arms[core::index(side)];
      if (arm.mode == core::ArmMode::active)
        robot.arms[core::index(side)].X_B_EE = arm.X_B_EE_target;
    }
    const std::size_t hand = core::index(participant.hand());
    const double hand_z = robot.arms[hand].X_B_EE.p.z;
    const bool closed = step.commands.arms[hand].gripper == core::GripperCommand::closed;
    if (closed && !was_closed) {
      ++out.closes;
      closed_at_z = hand_z;
    }
    was_closed = closed;
    if (bottle_rises && closed) centre[0][2] = 0.82 + (hand_z - closed_at_z);
  }
  out.failure = participant.failure();
  return out;
}

TEST(ParticipantRegrasp, AGraspThatLiftsTheBottleGoesOnAtOnce) {
  const GraspOutcome held = grasp(true);
  EXPECT_TRUE(held.stowed) << held.failure;
  EXPECT_EQ(held.closes, 1);
}

TEST(ParticipantRegrasp, AGraspThatLeavesTheBottleStandingIsTakenAgainThenGivenUp) {
  // Traced before the rule: a cloth pinch closed beside the particle, and the empty hand was
  // carried to the low table and "placed" there; the trial ended with the cloth where it was.
  const GraspOutcome missed = grasp(false);
  EXPECT_FALSE(missed.stowed);
  EXPECT_EQ(missed.closes, 3);  // the grasp and two more tries
  EXPECT_EQ(missed.failure, "gave_up:bottle grasp missed");
}

}  // namespace
}  // namespace bodyfollow::eval
