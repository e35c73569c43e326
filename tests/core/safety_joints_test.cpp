// Stage 3 rules on joint targets: position margin, velocity limit, per-tick maximum,
// singularity slow-down and halt (leaving allowed), non-finite proposals.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "safety_rig.hpp"

namespace bodyfollow::core::testing {
namespace {

const JointLimitConfig kJ{};
constexpr std::size_t kA1 = port_joint::arm_right_first;  // arm_right_1_joint

// Stage 3 alone (after a gate with fresh input), starting from the home joints.
struct LimitCase {
  SafetyRig rig;
  SafetyReport report;
  LimitResult run(double dt = 0.01) {
    static_cast<void>(rig.safety.gate(rig.world, rig.input, {true, 0, 0}, report));
    rig.proposal.dt = dt;
    return rig.safety.limit(rig.world, rig.proposal, report);
  }
  double& target(std::size_t j) { return rig.proposal.targets.position[j]; }
};

TEST(SafetyJoints, TargetBeyondTheLimitStopsAtTheMargin) {
  LimitCase c;
  c.target(kA1) = 5.0;
  double q = 0.0;
  for (int i = 0; i < 1000; ++i) q = c.run().targets.position[kA1];
  EXPECT_NEAR(q, kJ.arm_upper[0] - kJ.arm_margin[0], 1e-12);
  EXPECT_TRUE(c.report.arms[1].joints.position & 1u);
  c.target(kA1) = -5.0;
  for (int i = 0; i < 1000; ++i) q = c.run().targets.position[kA1];
  EXPECT_NEAR(q, kJ.arm_lower[0] + kJ.arm_margin[0], 1e-12);
}

TEST(SafetyJoints, StepIsCutToTheVelocityLimitTimesDt) {
  LimitCase c;
  const double q0 = c.rig.proposal.targets.position[kA1];
  c.target(kA1) = q0 + 0.5;
  const double q = c.run(0.01).targets.position[kA1];
  EXPECT_NEAR(q - q0, kJ.arm_velocity[0] * 0.01, 1e-12);
  EXPECT_TRUE(c.report.arms[1].joints.velocity & 1u);
}

TEST(SafetyJoints, StepIsCutToThePerTickMaximumOnALongTick) {
  LimitCase c;
  const double q0 = c.rig.proposal.targets.position[kA1];
  c.target(kA1) = q0 + 0.5;
  const double q = c.run(0.09).targets.position[kA1];  // 1.95 * 0.09 = 0.175 > 0.1
  EXPECT_NEAR(q - q0, kJ.arm_max_step, 1e-12);
  EXPECT_TRUE(c.report.arms[1].joints.step & 1u);
}

TEST(SafetyJoints, ZeroOrNonFiniteDtAllowsNoMotion) {
  for (const double dt : {0.0, -1.0, std::nan("")}) {
    LimitCase c;
    const double q0 = c.rig.proposal.targets.position[kA1];
    c.target(kA1) = q0 + 0.5;
    EXPECT_EQ(c.run(dt).targets.position[kA1], q0) << dt;
  }
}

TEST(SafetyJoints, AJointOutsideTheMarginMayOnlyMoveInward) {
  LimitCase c;
  const double outside = kJ.arm_upper[0] - 0.5 * kJ.arm_margin[0];
  c.rig.world.joint_positions[kA1] = outside;  // the first reference: measured
  c.target(kA1) = kJ.arm_upper[0] + 1.0;
  EXPECT_EQ(c.run().targets.position[kA1], outside);  // held, not pushed out
  c.target(kA1) = 0.0;
  EXPECT_LT(c.run().targets.position[kA1], outside);  // inward allowed
}

TEST(SafetyJoints, TorsoAndHeadHaveTheirOwnLimits) {
  LimitCase c;
  c.target(port_joint::torso) = 1.0;
  c.target(port_joint::head_pan) = -3.0;
  double torso = 0.0;
  double pan = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const LimitResult r = c.run();
    torso = r.targets.position[port_joint::torso];
    pan = r.targets.position[port_joint::head_pan];
  }
  EXPECT_NEAR(torso, kJ.torso_upper - kJ.torso_margin, 1e-12);
  EXPECT_NEAR(pan, kJ.head_lower[0] + kJ.head_margin, 1e-12);
}

TEST(SafetyJoints, NonFiniteArmProposalKeepsTheWholeArm) {
  LimitCase c;
  const LimitResult first = c.run();
  c.target(kA1 + 3) = std::numeric_limits<double>::quiet_NaN();
  c.target(kA1) += 0.01;
  const LimitResult r = c.run();
  for (std::size_t k = 0; k < kArmJointCount; ++k) {
    EXPECT_EQ(r.targets.position[kA1 + k], first.targets.position[kA1 + k]);
  }
  EXPECT_EQ(c.report.arms[1].hold, ArmHold::bad_target);
}

TEST(SafetyJoints, NoReferenceNoTargets) {
  LimitCase c;
  c.rig.world.joint_positions[0] = std::nan("");
  const LimitResult r = c.run();
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(c.report.joints_held);
}

TEST(SafetyJoints, FingersAreClampedIntoTheirRange) {
  LimitCase c;
  c.target(port_joint::gripper_left_first) = 0.2;
  c.target(port_joint::gripper_left_first + 1) = -0.1;
  const LimitResult r = c.run();
  EXPECT_EQ(r.targets.position[port_joint::gripper_left_first], kJ.finger_upper);
  EXPECT_EQ(r.targets.position[port_joint::gripper_left_first + 1], kJ.finger_lower);
}

// ---- singularities ------------------------------------------------------------------------

double step_with_condition(double condition, double condition_target) {
  LimitCase c;
  c.rig.world.arms[1].condition = condition;
  c.rig.proposal.condition_at_target[1] = condition_target;
  const double q0 = c.rig.proposal.targets.position[kA1];
  c.target(kA1) = q0 + 1.0;
  return c.run().targets.position[kA1] - q0;
}

TEST(SafetySingularity, FullSpeedBelowTheSlowThreshold) {
  EXPECT_NEAR(step_with_condition(16.9, 17.0), kJ.arm_velocity[0] * 0.01, 1e-12);
}

TEST(SafetySingularity, SlowsLinearlyBetweenSlowAndHalt) {
  const double full = kJ.arm_velocity[0] * 0.01;
  EXPECT_NEAR(step_with_condition(23.5, 24.0), 0.5 * full, 1e-12);
  EXPECT_NEAR(step_with_condition(27.4, 28.0), 0.2 * full, 1e-12);
}

TEST(SafetySingularity, HaltsAtTheHaltThresholdAndWhenUnknown) {
  EXPECT_EQ(step_with_condition(30.0, 31.0), 0.0);
  EXPECT_EQ(step_with_condition(std::numeric_limits<double>::infinity(), std::nan("")), 0.0);
  EXPECT_EQ(step_with_condition(std::nan(""), 5.0), 0.0);
  EXPECT_EQ(step_with_condition(25.0, std::nan("")), step_with_condition(25.0, 25.0));
}

TEST(SafetySingularity, AnUnfilledConditionNumberHaltsTheArm) {
  LimitCase c;
  c.rig.world.arms[1] = ArmWorld{kElbowRight, kHomeRight};  // condition left at its default
  c.rig.proposal.condition_at_target = JointProposal{}.condition_at_target;
  const double q0 = c.rig.proposal.targets.position[kA1];
  c.target(kA1) = q0 + 0.5;
  EXPECT_EQ(c.run().targets.position[kA1], q0);
  EXPECT_EQ(c.report.arms[1].singularity.scale, 0.0);
}

TEST(SafetySingularity, LeavingASingularityIsAllowed) {
  const double full = kJ.arm_velocity[0] * 0.01;
  EXPECT_NEAR(step_with_condition(35.0, 34.0), full, 1e-12);
  EXPECT_NEAR(step_with_condition(std::numeric_limits<double>::infinity(), 40.0), full, 1e-12);
  LimitCase c;
  c.rig.world.arms[1].condition = 35.0;
  c.rig.proposal.condition_at_target[1] = 34.0;
  static_cast<void>(c.run());
  EXPECT_TRUE(c.report.arms[1].singularity.leaving);
  EXPECT_FALSE(c.report.alerts.singular[1]);
}

TEST(SafetySingularity, AJointSpaceMoveIsNotSlowedNearASingularity) {
  // Homing through a near-singular posture: the condition number past the halt threshold
  // and rising along the path, yet the arm moves at its velocity limit.
  LimitCase c;
  c.rig.world.arms[1].condition = 35.0;
  c.rig.proposal.condition_at_target[1] = 36.0;
  c.rig.proposal.joint_space_move[1] = true;
  const double q0 = c.rig.proposal.targets.position[kA1];
  c.target(kA1) = q0 + 1.0;
  EXPECT_NEAR(c.run().targets.position[kA1] - q0, kJ.arm_velocity[0] * 0.01, 1e-12);
  EXPECT_EQ(c.report.arms[1].singularity.scale, 1.0);
  EXPECT_FALSE(c.report.alerts.singular[1]);
  // The other arm, teleoperated at the same condition numbers, is halted.
  c.rig.world.arms[0].condition = 35.0;
  c.rig.proposal.condition_at_target[0] = 36.0;
  static_cast<void>(c.run());
  EXPECT_EQ(c.report.arms[0].singularity.scale, 0.0);
}

TEST(SafetySingularity, ReportedAsAnAlert) {
  LimitCase c;
  c.rig.world.arms[0].condition = 20.0;
  c.rig.proposal.condition_at_target[0] = 21.0;
  static_cast<void>(c.run());
  EXPECT_TRUE(c.report.alerts.singular[0]);
  EXPECT_NEAR(c.report.arms[0].singularity.scale, 10.0 / 13.0, 1e-12);
}

}  // namespace
}  // namespace bodyfollow::core::testing
