// MujocoRobot behind RobotPort: joint targets are tracked, a base twist gives the matching
// odometry within the base limits, one seed gives one trajectory, the laser sees a table.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "allocation_counter.hpp"
#include "bodyfollow/sim/base_laser.hpp"
#include "bodyfollow/sim/mujoco_robot.hpp"
#include "bodyfollow/sim/robot_mjcf.hpp"
#include "bodyfollow/sim/scene_description.hpp"
#include "sim_test_support.hpp"

namespace bodyfollow::sim {
namespace {

namespace pj = core::port_joint;

SimConfig fast_config() {
  SimConfig config;
  config.lasers.enabled = false;
  return config;
}

std::filesystem::path training_scene() {
  return scene_mjcf_path(testing::source_dir(), "training");
}

// An empty room: the bare robot model.
std::filesystem::path bare_robot() {
  return robot_mjcf_path(testing::source_dir());
}

TEST(MujocoRobot, StartsAtTheHomePoseAndHoldsIt) {
  const SimConfig config = fast_config();
  MujocoRobot robot(bare_robot(), config);
  robot.advance(1.0);
  core::JointStates s;
  robot.read_joint_states(s);
  for (std::size_t i = 0; i < core::kPortJointCount; ++i) {
    EXPECT_NEAR(s.position[i], config.initial_joints[i], 2e-3) << core::kPortJointNames[i];
  }
}

TEST(MujocoRobot, TracksJointTargetsWithinTheirVelocityLimits) {
  MujocoRobot robot(bare_robot(), fast_config());
  core::JointStates start;
  robot.read_joint_states(start);
  core::JointTargets targets;
  targets.position = start.position;
  // PAL's "unfold_arm" pose (contact-free in this model) on both arms, torso up, head turned.
  constexpr double unfold[7] = {0.21, -0.2, 0.61, 1.15, -1.57, 0.2, 0.0};
  for (std::size_t k = 0; k < 7; ++k) {
    targets.position[pj::arm_left_first + k] = unfold[k];
    targets.position[pj::arm_right_first + k] = unfold[k];
  }
  targets.position[pj::torso] = 0.30;  // +0.15 m at 0.07 m/s: 2.1 s
  targets.position[pj::head_pan] = 0.8;
  targets.position[pj::head_tilt] = -0.5;
  robot.send_joint_targets(targets);

  // Halfway through the torso's travel it has moved no faster than 0.07 m/s.
  robot.advance(1.0);
  core::JointStates mid;
  robot.read_joint_states(mid);
  EXPECT_LE(mid.position[pj::torso] - start.position[pj::torso], 0.07 * 1.0 + 1e-3);
  EXPECT_GT(mid.position[pj::torso] - start.position[pj::torso], 0.05);

  robot.advance(3.0);
  core::JointStates end;
  robot.read_joint_states(end);
  for (std::size_t i = 0; i < pj::gripper_left_first; ++i) {
    EXPECT_NEAR(end.position[i], targets.position[i], 5e-3) << core::kPortJointNames[i];
  }
}

TEST(MujocoRobot, GripperFingersCloseAndOpen) {
  MujocoRobot robot(bare_robot(), fast_config());
  core::GripperTargets grippers;
  grippers.left.finger_position = 0.0;
  grippers.right.finger_position = 0.02;
  robot.send_gripper_targets(grippers);
  robot.advance(1.5);
  core::JointStates s;
  robot.read_joint_states(s);
  EXPECT_NEAR(s.position[pj::gripper_left_first], 0.0, 2e-3);
  EXPECT_NEAR(s.position[pj::gripper_left_first + 1], 0.0, 2e-3);
  EXPECT_NEAR(s.position[pj::gripper_right_first], 0.02, 2e-3);
  EXPECT_NEAR(s.position[pj::gripper_right_first + 1], 0.02, 2e-3);
}

TEST(MujocoRobot, BaseTwistGivesTheMatchingOdometry) {
  SimConfig config = fast_config();
  config.initial_base = {0.5, -0.2, 0.3};
  MujocoRobot robot(bare_robot(), config);
  const core::BaseTwistCommand twist{0.3, -0.2, 0.25};
  core::BaseOdometryState odom;
  // Ramp up at the acceleration limit, then hold the twist for 2 s (resent each tick).
  for (int k = 0; k < 100; ++k) {
    robot.send_base_twist(twist);
    robot.advance(0.01);
  }
  robot.read_odometry(odom);
  EXPECT_NEAR(odom.vx, 0.3, 1e-3);
  EXPECT_NEAR(odom.vy, -0.2, 1e-3);
  EXPECT_NEAR(odom.wz, 0.25, 1e-3);
  const core::BaseOdometryState before = odom;
  const double duration = 2.0;
  for (int k = 0; k < 200; ++k) {
    robot.send_base_twist(twist);
    robot.advance(0.01);
  }
  robot.read_odometry(odom);
  // A constant body twist traces an arc: integrate it in closed form from `before`.
  const double yaw0 = before.yaw;
  const double yaw1 = yaw0 + twist.wz * duration;
  const double w = twist.wz;
  const double dx = (twist.vx * (std::sin(yaw1) - std::sin(yaw0)) +
                     twist.vy * (std::cos(yaw1) - std::cos(yaw0))) /
                    w;
  const double dy = (-twist.vx * (std::cos(yaw1) - std::cos(yaw0)) +
                     twist.vy * (std::sin(yaw1) - std::sin(yaw0))) /
                    w;
  EXPECT_NEAR(odom.yaw, yaw1, 2e-3);
  EXPECT_NEAR(odom.x, before.x + dx, 5e-3);
  EXPECT_NEAR(odom.y, before.y + dy, 5e-3);
}

TEST(MujocoRobot, BaseRespectsVelocityAndAccelerationLimitsAndReportsTheClamp) {
  const SimConfig config = fast_config();
  MujocoRobot robot(bare_robot(), config);
  robot.send_base_twist({3.0, 0.0, 0.0});
  EXPECT_TRUE(robot.last_command_clamped());
  for (int k = 0; k < 5; ++k) {
    robot.send_base_twist({3.0, 0.0, 0.0});
    robot.advance(0.1);
  }
  core::BaseOdometryState odom;
  robot.read_odometry(odom);
  EXPECT_NEAR(odom.vx, config.base.linear_acceleration * 0.5, 0.01);
  for (int k = 0; k < 30; ++k) {
    robot.send_base_twist({3.0, 0.0, 0.0});
    robot.advance(0.1);
  }
  robot.read_odometry(odom);
  EXPECT_NEAR(odom.vx, config.base.linear_velocity, 1e-3);
  // Without new commands the base stops after the command timeout.
  robot.advance(3.0);
  robot.read_odometry(odom);
  EXPECT_NEAR(odom.vx, 0.0, 1e-3);
}

TEST(MujocoRobot, OneSeedGivesOneTrajectory) {
  auto run = [](std::uint64_t seed) {
    SimConfig config;
    config.seed = seed;
    config.lasers.noise_stddev = 0.01;
    MujocoRobot robot(training_scene(), config);
    core::JointTargets targets;
    core::JointStates s;
    robot.read_joint_states(s);
    targets.position = s.position;
    targets.position[pj::arm_left_first] = 0.3;
    targets.position[pj::torso] = 0.25;
    robot.send_joint_targets(targets);
    for (int k = 0; k < 50; ++k) {
      robot.send_base_twist({0.2, 0.1, 0.1});
      robot.advance(0.01);
    }
    robot.read_joint_states(s);
    core::LaserScan scan;
    (void)robot.read_laser(core::LaserId::front, scan);
    return std::make_pair(
        std::vector<double>(robot.data().qpos, robot.data().qpos + robot.model().nq), scan.ranges);
  };
  const auto a = run(7);
  const auto b = run(7);
  const auto c = run(8);
  EXPECT_EQ(a.first, b.first);    // bit-identical physics
  EXPECT_EQ(a.second, b.second);  // and identical sensor noise
  EXPECT_NE(a.second, c.second);  // the seed drives the noise
}

TEST(MujocoRobot, AdvanceDoesNotAllocate) {
  MujocoRobot robot(training_scene(), SimConfig{});
  core::LaserScan scan;
  (void)robot.read_laser(core::LaserId::front, scan);  // sizes the caller's scan once
  core::JointStates s;
  robot.advance(0.2);
  testing::AllocationScope scope;
  for (int k = 0; k < 20; ++k) {
    robot.send_base_twist({0.1, 0.0, 0.0});
    robot.advance(0.01);
    robot.read_joint_states(s);
    (void)robot.read_laser(core::LaserId::front, scan);
  }
  EXPECT_EQ(scope.allocations(), 0u);
}

TEST(BaseLaser, SeesTheTableAtTheRightRange) {
  // training: table_high spans x 0.55..1.15, y 0.15..0.75 from the floor up.
  const auto scene = load_scene_description(scene_yaml_path(testing::source_dir(), "training"));
  MujocoRobot robot(training_scene(), SimConfig{});
  core::LaserScan scan;
  ASSERT_EQ(robot.read_laser(core::LaserId::front, scan), core::PortStatus::ok);
  ASSERT_GE(scan.ranges.size(), 200u);
  EXPECT_NEAR(scan.angle_increment * static_cast<double>(scan.ranges.size() - 1),
              270.0 * 3.141592653589793 / 180.0, 1e-9);
  // The front laser's pose in the world, and the ray towards the table's near face.
  const mjModel& m = robot.model();
  const mjData& d = robot.data();
  const int body = mj_name2id(&m, mjOBJ_BODY, "base_front_laser_link");
  const double* p = d.xpos + 3 * body;
  const double* R = d.xmat + 9 * body;
  const double table_face_x = scene.furniture[0].center[0] - scene.furniture[0].size[0] / 2;
  // Find the ray pointing straight ahead (+x in the world) and check its range.
  std::size_t best = 0;
  double best_dot = -2.0;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const double wx = R[0] * std::cos(a) + R[1] * std::sin(a);
    if (wx > best_dot) {
      best_dot = wx;
      best = i;
    }
  }
  // Straight ahead of the front laser (y = -0.18) is table_low (x from 0.55 too).
  EXPECT_NEAR(scan.ranges[best], table_face_x - p[0], 0.01);
  // Rays that miss all furniture read infinity; a later read without a new scan is stale.
  core::LaserScan again;
  EXPECT_EQ(robot.read_laser(core::LaserId::front, again), core::PortStatus::stale);
}

TEST(BaseLaser, EveryRayGivesWhatMjRayGives) {
  // The scan tests only the geoms whose bounding sphere crosses its plane; every ray must
  // still give mj_ray's distance and geom, bit for bit. The cleaning scene has the most
  // furniture, three bottles and the cloth; the robot drives and turns so that the rays
  // sweep it from several poses.
  MujocoRobot robot(scene_mjcf_path(testing::source_dir(), "cleaning"), SimConfig{});
  LaserConfig config;
  config.noise_stddev = 0.0;
  BaseLaser front(robot.model(), "base_front_laser_link", config);
  BaseLaser rear(robot.model(), "base_rear_laser_link", config);
  mjtByte groups[mjNGROUP];
  for (int g = 0; g < mjNGROUP; ++g) groups[g] = g == kRobotGeomGroup ? 0 : 1;
  std::mt19937_64 rng(1);
  int hits = 0;
  for (int pose = 0; pose < 6; ++pose) {
    for (int k = 0; k < 40; ++k) {
      robot.send_base_twist({0.25, 0.1 * (pose % 3 - 1), 0.6});
      robot.advance(0.01);
    }
    for (BaseLaser* laser : {&front, &rear}) {
      core::LaserScan scan;
      laser->scan(robot.model(), robot.data(), 0.0, rng, scan);
      const mjData& d = robot.data();
      const double* p = d.xpos + 3 * laser->body();
      const double* R = d.xmat + 9 * laser->body();
      for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
        const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
        const mjtNum direction[3] = {R[0] * std::cos(a) + R[1] * std::sin(a),
                                     R[3] * std::cos(a) + R[4] * std::sin(a),
                                     R[6] * std::cos(a) + R[7] * std::sin(a)};
        int geom = -1;
        const double expected = mj_ray(&robot.model(), &d, p, direction, groups, 1, -1, &geom);
        int ours_geom = -1;
        const double ours = laser->cast(robot.model(), d, p, direction, ours_geom);
        ASSERT_EQ(ours, expected) << "pose " << pose << " ray " << i;
        ASSERT_EQ(ours_geom, geom) << "pose " << pose << " ray " << i;
        const bool hit = expected >= config.range_min && expected <= config.range_max;
        const float range =
            hit ? static_cast<float>(expected) : std::numeric_limits<float>::infinity();
        ASSERT_EQ(scan.ranges[i], range) << "pose " << pose << " ray " << i;
        if (hit) ++hits;
      }
    }
  }
  EXPECT_GT(hits, 1000);  // the rays do see the furniture
}

}  // namespace
}  // namespace bodyfollow::sim
