// TaskMonitor: object positions from the MuJoCo state, the placed / task-complete events of
// an object put into its target, no grasp without both fingers, a bottle knocked over, no
// allocation per update.
#include <gtest/gtest.h>

#include <cmath>

#include "allocation_counter.hpp"
#include "bodyfollow/sim/mujoco_robot.hpp"
#include "bodyfollow/sim/scene_description.hpp"
#include "bodyfollow/sim/task_monitor.hpp"
#include "sim_test_support.hpp"

namespace bodyfollow::sim {
namespace {

struct Scene {
  explicit Scene(const std::string& name)
      : description(load_scene_description(scene_yaml_path(testing::source_dir(), name))),
        robot(scene_mjcf_path(testing::source_dir(), name), config()),
        monitor(robot.model(), description) {}
  static SimConfig config() {
    SimConfig c;
    c.lasers.enabled = false;
    return c;
  }
  // Advances `seconds` in 10 ms ticks; counts the events of each kind (object `object`).
  std::array<int, kTaskEventNames.size()> run(double seconds) {
    std::array<int, kTaskEventNames.size()> counts{};
    for (int i = 0; i < static_cast<int>(seconds / 0.01 + 0.5); ++i) {
      robot.advance(0.01);
      monitor.update(robot.data(), robot.time());
      for (const TaskEvent& e : monitor.events()) ++counts[static_cast<std::size_t>(e.kind)];
    }
    return counts;
  }
  SceneDescription description;
  MujocoRobot robot;
  TaskMonitor monitor;
};

// Moves a rigid object's free joint so its bottom centre is at p, its axis turned by `tilt`
// (rad) about the world x axis.
void put(MujocoRobot& robot, const std::string& name, const Vec3& p, double tilt = 0.0) {
  const mjModel& m = robot.model();
  const int body = mj_name2id(&m, mjOBJ_BODY, name.c_str());
  ASSERT_GE(body, 0) << name;
  const int q = m.jnt_qposadr[m.body_jntadr[body]];
  mjData& d = robot.mutable_data();
  for (int k = 0; k < 3; ++k) d.qpos[q + k] = p[static_cast<std::size_t>(k)];
  const double quat[4] = {std::cos(tilt / 2), std::sin(tilt / 2), 0.0, 0.0};
  for (int k = 0; k < 4; ++k) d.qpos[q + 3 + k] = quat[k];
  for (int k = 0; k < 6; ++k) d.qvel[m.jnt_dofadr[m.body_jntadr[body]] + k] = 0.0;
  mj_forward(&m, &d);
}

TEST(TaskMonitor, ReportsObjectCentresAtTheirStartPoses) {
  Scene s("cleaning");
  s.run(0.5);
  ASSERT_EQ(s.monitor.object_count(), s.description.objects.size());
  for (std::size_t i = 0; i < s.description.objects.size(); ++i) {
    const SceneObject& o = s.description.objects[i];
    const Vec3& c = s.monitor.object_positions()[i];
    const double h = o.kind == ObjectKind::cloth ? 0.0 : object_shape(o.kind).height / 2;
    EXPECT_NEAR(c[0], o.position[0], 0.01) << o.name;
    EXPECT_NEAR(c[1], o.position[1], 0.01) << o.name;
    EXPECT_NEAR(c[2], o.position[2] + h, 0.015) << o.name;
    EXPECT_FALSE(s.monitor.placed(i)) << o.name;
    EXPECT_FALSE(s.monitor.grasped(i)) << o.name;
  }
  EXPECT_FALSE(s.monitor.task_complete());
}

TEST(TaskMonitor, AnObjectRestingInItsTargetIsPlacedAndCompletesTheTask) {
  Scene s("training");
  const auto before = s.run(0.5);
  EXPECT_EQ(before[static_cast<std::size_t>(TaskEventKind::placed)], 0);
  // Set the bottle down on the low table (its target), 5 mm above the top.
  put(s.robot, "bottle", {0.85, -0.45, 0.555});
  const auto after = s.run(1.0);
  EXPECT_EQ(after[static_cast<std::size_t>(TaskEventKind::placed)], 1);
  EXPECT_EQ(after[static_cast<std::size_t>(TaskEventKind::task_complete)], 1);
  EXPECT_EQ(after[static_cast<std::size_t>(TaskEventKind::grasped)], 0);
  EXPECT_TRUE(s.monitor.placed(0));
  EXPECT_TRUE(s.monitor.task_complete());
  // Taken out of the target again: no longer placed, the task no longer complete.
  put(s.robot, "bottle", {0.7, 0.3, 0.755});
  s.run(0.5);
  EXPECT_FALSE(s.monitor.placed(0));
  EXPECT_FALSE(s.monitor.task_complete());
}

TEST(TaskMonitor, AnObjectDroppedOutsideItsTargetIsNotPlaced) {
  Scene s("training");
  put(s.robot, "bottle", {0.7, 0.3, 0.85});  // dropped 10 cm onto the high table
  const auto counts = s.run(1.5);
  EXPECT_EQ(counts[static_cast<std::size_t>(TaskEventKind::placed)], 0);
  EXPECT_EQ(counts[static_cast<std::size_t>(TaskEventKind::grasped)], 0);  // no fingers
  EXPECT_FALSE(s.monitor.placed(0));
}

TEST(TaskMonitor, ABottleLyingOnItsSideIsKnockedOverOnce) {
  Scene s("training");
  const auto standing = s.run(0.5);
  EXPECT_EQ(standing[static_cast<std::size_t>(TaskEventKind::knocked_over)], 0);
  EXPECT_FALSE(s.monitor.knocked_over(0));
  // Laid on its side on the low table: knocked over, reported once however long it lies.
  put(s.robot, "bottle", {0.85, -0.45, 0.585}, 1.5707963);
  const auto lying = s.run(1.5);
  EXPECT_EQ(lying[static_cast<std::size_t>(TaskEventKind::knocked_over)], 1);
  EXPECT_TRUE(s.monitor.knocked_over(0));
  // The low table is its target, but lying there it is not placed (its centre is inside).
  EXPECT_EQ(lying[static_cast<std::size_t>(TaskEventKind::placed)], 0);
  EXPECT_FALSE(s.monitor.placed(0));
  EXPECT_FALSE(s.monitor.task_complete());
  // Stood up again: no longer knocked over, and placed.
  put(s.robot, "bottle", {0.85, -0.45, 0.555});
  const auto upright = s.run(0.5);
  EXPECT_FALSE(s.monitor.knocked_over(0));
  EXPECT_EQ(upright[static_cast<std::size_t>(TaskEventKind::placed)], 1);
  EXPECT_TRUE(s.monitor.placed(0));
}

TEST(TaskMonitor, ABottleLyingInItsBinIsPlacedNotKnockedOver) {
  // Dropped into the collecting bin, it lies on its side on the bin's floor (0.015 m): still
  // placed into the bin, as the task asks.
  Scene s("collecting");
  put(s.robot, "bottle", {0.7, 0.10, 0.05}, 1.5707963);
  const auto lying = s.run(1.5);
  EXPECT_EQ(lying[static_cast<std::size_t>(TaskEventKind::knocked_over)], 0);
  EXPECT_FALSE(s.monitor.knocked_over(0));
  EXPECT_EQ(lying[static_cast<std::size_t>(TaskEventKind::placed)], 1);
  EXPECT_TRUE(s.monitor.placed(0));
  // Lying on the table it came from, it fell over.
  put(s.robot, "bottle", {0.7, 1.35, 0.785}, 1.5707963);
  const auto fallen = s.run(1.5);
  EXPECT_EQ(fallen[static_cast<std::size_t>(TaskEventKind::knocked_over)], 1);
  EXPECT_FALSE(s.monitor.placed(0));
}

TEST(TaskMonitor, RejectsAModelWithoutTheSceneObjects) {
  Scene s("training");
  SceneDescription other =
      load_scene_description(scene_yaml_path(testing::source_dir(), "transferring"));
  EXPECT_THROW(TaskMonitor(s.robot.model(), other), std::invalid_argument);
}

TEST(TaskMonitor, UpdateDoesNotAllocate) {
  Scene s("cleaning");
  s.run(0.1);
  const testing::AllocationScope scope;
  for (int i = 0; i < 50; ++i) {
    s.robot.advance(0.01);
    s.monitor.update(s.robot.data(), s.robot.time());
  }
  EXPECT_EQ(scope.allocations(), 0u);
}

}  // namespace
}  // namespace bodyfollow::sim
