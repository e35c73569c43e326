// The session loop on the MuJoCo robot: an arm follows its controller from where it stands
// (no jump on activation), the loop is deterministic for a seed, and a tick allocates
// nothing.
#include <gtest/gtest.h>

#include <cmath>

#include "allocation_counter.hpp"
#include "bodyfollow/core/arm_config.hpp"
#include "bodyfollow/core/eigen_conversions.hpp"
#include "session_rig.hpp"

namespace bodyfollow::session {
namespace {

using testing::resting_operator;
using testing::SessionRig;

constexpr std::size_t kRight = core::index(core::Side::right);

// Runs `seconds` of ticks with the same input.
void hold(Session& loop, const core::OperatorInput& input, double seconds) {
  const long ticks = std::lround(seconds / loop.period());
  for (long k = 0; k < ticks; ++k) (void)loop.tick(input, core::Perception{});
}

double max_joint_change(const core::ArmJoints& a, const core::ArmJoints& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

// The headset raised by the camera's pitch offset (0.52 rad), so the head tilt is 0: inside
// eq. 2's thresholds, the torso holds still and only the arm moves.
core::OperatorInput steady_operator() {
  core::OperatorInput input = resting_operator();
  input.headset.R_O_H =
      core::to_quat(Eigen::Quaterniond(Eigen::AngleAxisd(-0.52, Eigen::Vector3d::UnitY())));
  return input;
}

// The right arm taken (a grip press after 0.3 s of rest).
void activate_right_arm(Session& loop, core::OperatorInput& input) {
  hold(loop, input, 0.3);
  input.hands[kRight].grip = true;
  hold(loop, input, 0.05);
  input.hands[kRight].grip = false;
}

// The right controller moved by (dx, 0, dz) at a steady pace over `ticks` ticks.
void move_right_controller(Session& loop, core::OperatorInput& input, double dx, double dz,
                           int ticks) {
  const core::Vec3 c0 = input.hands[kRight].X_O_C.p;
  for (int k = 1; k <= ticks; ++k) {
    input.hands[kRight].X_O_C.p = {c0.x + dx * k / ticks, c0.y, c0.z + dz * k / ticks};
    (void)loop.tick(input, core::Perception{});
  }
}

TEST(Session, ActivatingAnArmDoesNotMoveIt) {
  SessionRig rig;
  core::OperatorInput input = steady_operator();
  hold(*rig.loop, input, 0.5);
  const core::ArmJoints before = rig.loop->observe().arms[kRight].q;
  input.hands[kRight].grip = true;
  hold(*rig.loop, input, 0.05);
  input.hands[kRight].grip = false;
  hold(*rig.loop, input, 0.5);
  EXPECT_EQ(rig.loop->last().step.commands.arms[kRight].mode, core::ArmMode::active);
  EXPECT_LT(max_joint_change(rig.loop->observe().arms[kRight].q, before), 0.01);
}

TEST(Session, AnActiveArmFollowsItsControllerDisplacement) {
  SessionRig rig;
  core::OperatorInput input = steady_operator();
  activate_right_arm(*rig.loop, input);
  hold(*rig.loop, input, 0.2);
  const Eigen::Vector3d start = core::to_eigen(rig.loop->observe().arms[kRight].X_B_EE.p);
  // 10 cm forward and 5 cm up over one second, then hold.
  move_right_controller(*rig.loop, input, 0.1, 0.05, 100);
  hold(*rig.loop, input, 1.5);
  const Eigen::Vector3d end = core::to_eigen(rig.loop->observe().arms[kRight].X_B_EE.p);
  EXPECT_NEAR(end.x() - start.x(), 0.10, 0.01);
  EXPECT_NEAR(end.y() - start.y(), 0.0, 0.01);
  EXPECT_NEAR(end.z() - start.z(), 0.05, 0.01);
  EXPECT_EQ(rig.loop->last().ik[kRight].status, kinematics::IkStatus::solved);
}

TEST(Session, HomingMovesEveryJointAlongOneStraightLineToHome) {
  // As play_motion interpolates a home motion: at every tick each joint has come the same
  // fraction of its way home. Sent home in one step (before), each joint went at its own
  // limit, the quick ones ahead, and the hand swung 0.12 m forward off the joint-space line
  // into a bottle it had just placed on a shelf.
  SessionRig rig;
  core::OperatorInput input = steady_operator();
  activate_right_arm(*rig.loop, input);
  // The hand 20 cm forward and 15 cm up: away from home in most joints.
  move_right_controller(*rig.loop, input, 0.2, 0.15, 150);
  hold(*rig.loop, input, 1.0);
  const core::ArmJoints home = core::ArmConfig{}.home;
  core::ArmJoints start{};
  const auto measured_arm = [&] { return rig.loop->observe().arms[kRight].q; };
  start = measured_arm();
  input.hands[kRight].menu = true;
  hold(*rig.loop, input, 0.05);
  input.hands[kRight].menu = false;
  double worst_spread = 0.0;
  int far_joints = 0;
  for (int k = 0; k < 300; ++k) {
    (void)rig.loop->tick(input, core::Perception{});
    const core::ArmJoints q = measured_arm();
    double lo = 1.0, hi = 0.0;
    far_joints = 0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      const double way = home[i] - start[i];
      if (std::abs(way) < 0.2) continue;  // progress of a short way is mostly rounding
      ++far_joints;
      const double progress = (q[i] - start[i]) / way;
      lo = std::min(lo, progress);
      hi = std::max(hi, progress);
    }
    worst_spread = std::max(worst_spread, hi - lo);
  }
  EXPECT_GE(far_joints, 3);
  EXPECT_LT(worst_spread, 0.1);  // the servos lag a little (0.07); sent in one step: 0.83
  EXPECT_LT(max_joint_change(measured_arm(), home), 0.03);  // and it gets there
}

TEST(Session, OneSeedGivesOneTrajectory) {
  const auto run = [] {
    SessionRig rig;
    core::OperatorInput input = steady_operator();
    std::vector<PortCommands> sent;
    for (int k = 0; k < 150; ++k) {
      input.hands[kRight].grip = k == 10;
      input.hands[kRight].X_O_C.p.x = 0.3 + (k > 20 ? 0.001 * (k - 20) : 0.0);
      sent.push_back(rig.loop->tick(input, core::Perception{}).sent);
    }
    return sent;
  };
  const std::vector<PortCommands> a = run();
  const std::vector<PortCommands> b = run();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_TRUE(a[k] == b[k]) << "tick " << k;
}

TEST(Session, ATickAllocatesNothing) {
  SessionRig rig;
  core::OperatorInput input = steady_operator();
  input.hands[kRight].grip = true;
  hold(*rig.loop, input, 0.05);
  input.hands[kRight].grip = false;
  hold(*rig.loop, input, 0.2);  // lasers and buffers sized by their first use
  bodyfollow::testing::AllocationScope scope;
  for (int k = 0; k < 50; ++k) {
    input.hands[kRight].X_O_C.p.x += 0.001;
    (void)rig.loop->tick(input, core::Perception{});
  }
  EXPECT_EQ(scope.allocations(), 0u);
}

}  // namespace
}  // namespace bodyfollow::session
