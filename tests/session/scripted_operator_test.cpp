// The demo's scripted operator on the simulated robot: it looks at the object through the
// headset (the head turns toward it), activates its arm without a jump and reaches the
// pre-grasp pose in front of the object.
#include <gtest/gtest.h>

#include <cmath>

#include "bodyfollow/session/scripted_operator.hpp"
#include "session_rig.hpp"

namespace bodyfollow::session {
namespace {

using testing::SessionRig;

constexpr std::size_t kRight = core::index(core::Side::right);

struct OperatorRun {
  SessionRig rig;
  core::Vec3 p_W_object;
  ScriptedOperator op;

  OperatorRun()
      : p_W_object{rig.scene.objects[0].position[0], rig.scene.objects[0].position[1],
                   rig.scene.objects[0].position[2]},
        op(ScriptedOperatorConfig{}, p_W_object, {0.67, -0.27, 0.55}) {}

  // Ticks until the operator reaches `phase` or `seconds` pass; false on time-out.
  bool run_until(OperatorPhase phase, double seconds) {
    const double end = rig.loop->time() + seconds;
    while (rig.loop->time() < end) {
      OperatorView view;
      view.t = rig.loop->time();
      view.robot = rig.loop->observe();
      view.p_W_object = p_W_object;  // the bottle stands still until touched
      (void)rig.loop->tick(op.act(view), core::Perception{});
      if (op.phase() == phase) return true;
    }
    return false;
  }
};

TEST(ScriptedOperator, LooksAtTheObjectThroughTheHeadset) {
  OperatorRun run;
  ASSERT_TRUE(run.run_until(OperatorPhase::activate, 2.0));
  // The head pan points at the bottle's grasp height from the head (about 0.4 rad left in
  // the training scene); the base has not moved.
  const core::RobotState& robot = run.rig.loop->observe();
  const double bearing =
      std::atan2(run.p_W_object.y - robot.odometry.y, run.p_W_object.x - 0.05 - robot.odometry.x);
  EXPECT_NEAR(run.rig.loop->last().step.commands.head.pan, bearing, 0.02);
  EXPECT_NEAR(robot.head_pan, bearing, 0.05);
  EXPECT_LT(robot.head_tilt, 0.0);  // looking down at the table
}

TEST(ScriptedOperator, ActivatesWithoutAJumpAndReachesThePreGrasp) {
  OperatorRun run;
  ASSERT_TRUE(run.run_until(OperatorPhase::pre_grasp, 3.0));
  const core::Pose target = run.rig.loop->last().step.commands.arms[kRight].X_B_EE_target;
  const core::Pose measured = run.rig.loop->observe().arms[kRight].X_B_EE;
  EXPECT_LT(
      std::hypot(target.p.x - measured.p.x, target.p.y - measured.p.y, target.p.z - measured.p.z),
      0.03);
  ASSERT_TRUE(run.run_until(OperatorPhase::grasp, 20.0)) << "pre-grasp not reached";
  // In front of the bottle, on the line from the robot to it, the gripper pointing at it:
  // the grasping frame stops approach_distance + pad_reach (0.12 + 0.05 m) short of its axis.
  const core::RobotState& robot = run.rig.loop->observe();
  const double c = std::cos(robot.odometry.yaw), s = std::sin(robot.odometry.yaw);
  const core::Vec3 p_B = robot.arms[kRight].X_B_EE.p;
  const double x_W = robot.odometry.x + c * p_B.x - s * p_B.y;
  const double y_W = robot.odometry.y + s * p_B.x + c * p_B.y;
  const ScriptedOperatorConfig defaults;
  EXPECT_NEAR(std::hypot(x_W - run.p_W_object.x, y_W - run.p_W_object.y),
              defaults.approach_distance + defaults.pad_reach, 0.03);
}

}  // namespace
}  // namespace bodyfollow::session
