// A grasp that misses (participant.cpp, Step::pull_back), and where a cloth pinch closes,
// without the simulator: the participant reads only the view it is given. The view here is a
// robot that does what the operator asks, exactly: the base stands where the participant
// drives it, the torso is where the controller puts its target, and each arm's end effector is
// where the project's own controller (core::Controller: the clutch, Algorithm 1) puts its
// target. The object either rises with the closed hand or stays where it lay (the fingers
// closed beside it).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "bodyfollow/core/controller.hpp"
#include "bodyfollow/eval/participant.hpp"
#include "bodyfollow/eval/participant_body.hpp"
#include "ideal_robot.hpp"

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

// A cloth lying flat on a 0.75 m table ahead of the robot.
ObjectTask cloth_on_a_table() {
  ObjectTask task = bottle_on_a_table();
  task.object = "cloth";
  task.kind = sim::ObjectKind::cloth;
  task.height = 0.01;
  task.p_W_start = {0.8, 0.2, 0.75};
  return task;
}

// Its 3x3 particles, 0.115 m apart, the cloth turned by `yaw` about its centre.
std::vector<sim::Vec3> cloth_particles(const sim::Vec3& centre, double yaw) {
  std::vector<sim::Vec3> points;
  for (int i = -1; i <= 1; ++i) {
    for (int j = -1; j <= 1; ++j) {
      const double x = 0.115 * i, y = 0.115 * j;
      points.push_back({centre[0] + std::cos(yaw) * x - std::sin(yaw) * y,
                        centre[1] + std::sin(yaw) * x + std::cos(yaw) * y, centre[2]});
    }
  }
  return points;
}

struct GraspOutcome {
  int closes = 0;  // trigger presses that closed the hand
  bool stowed = false;
  std::string failure;
  sim::Vec3 first_close_W{};  // the grasp frame when the hand first closed
};

// `points`: the object's particles as the view shows them (empty: a rigid object).
GraspOutcome grasp(const ObjectTask& task, sim::Vec3 centre_W, std::span<const sim::Vec3> points,
                   bool object_rises) {
  const ParticipantProfile profile = sample_participant_profile(4);
  SimulatedParticipant participant({task}, "baseline", profile, core::ControllerConfig{}, 0.01, 4);
  participant.set_furniture({Footprint{0.7, -0.5, 1.3, 0.5}});
  core::RobotState robot;
  robot.torso = 0.15;
  for (auto& arm : robot.arms) {
    arm.X_B_EE = {{0.2, 0.2, 0.7}, {1.0, 0.0, 0.0, 0.0}};
  }
  robot.arms[core::index(core::Side::right)].X_B_EE.p.y = -0.2;
  std::array<sim::Vec3, 1> centre{centre_W};
  const std::array<std::span<const sim::Vec3>, 1> object_points{points};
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
    view.object_points = object_points;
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
    follow_commands(step, robot);
    const std::size_t hand = core::index(participant.hand());
    const double hand_z = robot.arms[hand].X_B_EE.p.z;
    const bool closed = step.commands.arms[hand].gripper == core::GripperCommand::closed;
    if (closed && !was_closed) {
      if (++out.closes == 1) {
        const core::Pose& ee = robot.arms[hand].X_B_EE;
        const core::BaseOdometry& o = robot.odometry;
        out.first_close_W = {o.x + std::cos(o.yaw) * ee.p.x - std::sin(o.yaw) * ee.p.y,
                             o.y + std::sin(o.yaw) * ee.p.x + std::cos(o.yaw) * ee.p.y, ee.p.z};
      }
      closed_at_z = hand_z;
    }
    was_closed = closed;
    if (object_rises && closed) centre[0][2] = centre_W[2] + (hand_z - closed_at_z);
  }
  out.failure = participant.failure();
  return out;
}

GraspOutcome grasp(bool bottle_rises) {
  return grasp(bottle_on_a_table(), {0.75, 0.2, 0.82}, {}, bottle_rises);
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

// The pinch goes over the cloth's edge particle as the cloth lies, not over where the edge's
// middle would be were the cloth square to the robot: turned 20 degrees, that point was 4 cm
// off the particle along the closing fingers, and the pinch closed beside it three times
// (traced in a study trial: seed 1, participant 1). Fails without the particles in the view
// (the pinch then closes about 4 cm from the particle).
TEST(ParticipantRegrasp, APinchClosesOverTheClothsEdgeParticleAsItLies) {
  const ObjectTask task = cloth_on_a_table();
  const sim::Vec3 centre{0.8, 0.2, 0.755};
  const std::vector<sim::Vec3> points = cloth_particles(centre, 0.35);
  const GraspOutcome pinch = grasp(task, centre, points, false);
  ASSERT_GE(pinch.closes, 1) << pinch.failure;
  double nearest = 1.0;
  for (const sim::Vec3& p : points) {
    nearest =
        std::min(nearest, std::hypot(p[0] - pinch.first_close_W[0], p[1] - pinch.first_close_W[1]));
  }
  EXPECT_LT(nearest, 0.01) << "closed at " << pinch.first_close_W[0] << ", "
                           << pinch.first_close_W[1];
}

}  // namespace
}  // namespace bodyfollow::eval
