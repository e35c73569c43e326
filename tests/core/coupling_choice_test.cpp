// Eq. 6 (saturated torso sum) and eq. 7 (one base direction by priority) through the step.
#include <gtest/gtest.h>

#include <array>

#include "controller_rig.hpp"

namespace bodyfollow::core::testing {
namespace {

TEST(Eq6, HeadAndArmTermsSaturateAtVT) {
  Rig rig;
  rig.head_to(0.0, 0.40);                                              // eq. 2: +v_T
  const StepResult r = rig.activate_at(Side::left, {0.3, 0.2, 1.05});  // eq. 4: +v_T
  EXPECT_DOUBLE_EQ(r.commands.torso.velocity, 0.07);
  EXPECT_EQ(r.explanation.torso.rule, Rule::eq6_torso_sum);
  EXPECT_TRUE(r.explanation.torso.saturated);
  EXPECT_DOUBLE_EQ(r.explanation.torso_terms.sum, 0.14);
  EXPECT_EQ(r.explanation.torso.cause.rule, Rule::eq2_head_tilt);  // first nonzero term
}

TEST(Eq6, OpposingTermsCancel) {
  Rig rig;
  rig.head_to(0.0, 0.40);                                                // +v_T
  const StepResult r = rig.activate_at(Side::right, {0.3, -0.2, 0.45});  // -v_T
  EXPECT_EQ(r.commands.torso.velocity, 0.0);
  EXPECT_EQ(r.explanation.torso.rule, Rule::eq6_torso_sum);
  EXPECT_FALSE(r.explanation.torso.saturated);
}

TEST(Eq6, ThreeTermsDownSaturateAtMinusVT) {
  Rig rig;
  rig.head_to(0.0, -0.60);
  static_cast<void>(rig.activate_at(Side::left, {0.3, 0.2, 0.45}));
  const StepResult r = rig.activate_at(Side::right, {0.3, -0.2, 0.45});
  EXPECT_DOUBLE_EQ(r.commands.torso.velocity, -0.07);
  EXPECT_DOUBLE_EQ(r.explanation.torso_terms.sum, -0.21);
  EXPECT_TRUE(r.explanation.torso.saturated);
}

TEST(Eq6, OnlyActiveArmsAreSummed) {
  Rig rig;
  static_cast<void>(rig.activate_at(Side::left, {0.3, 0.2, 1.05}));
  rig.arm(Side::right).X_B_EE.p = {0.3, -0.2, 1.05};  // paused arm high: ignored
  const StepResult r = rig.tick();
  EXPECT_DOUBLE_EQ(r.commands.torso.velocity, 0.07);
  EXPECT_EQ(r.explanation.torso.rule, Rule::eq4_arm_height);
}

enum class Zone { inside, above, below };
constexpr std::array<Zone, 3> kZones{Zone::inside, Zone::above, Zone::below};

double x_in(Zone z) {
  return z == Zone::inside ? 0.3 : (z == Zone::above ? 0.75 : 0.05);
}
double y_in(Zone z, Side side) {
  if (z == Zone::above) return 0.55;
  if (z == Zone::below) return -0.55;
  return side == Side::left ? 0.2 : -0.2;
}

// Every combination of active boundaries over both arms (3^4 = 81): the paper's priority
// backward > sideways > forward, one axis at a time; opposing sideways with nothing
// backward hold.
TEST(Eq7, PriorityOrderHoldsForEveryCombinationOfBoundaries) {
  const double v = 0.10;
  for (const Zone lx : kZones) {
    for (const Zone ly : kZones) {
      for (const Zone rx : kZones) {
        for (const Zone ry : kZones) {
          Rig rig;
          static_cast<void>(rig.activate_at(Side::left, {x_in(lx), y_in(ly, Side::left), 0.75}));
          const StepResult r =
              rig.activate_at(Side::right, {x_in(rx), y_in(ry, Side::right), 0.75});
          const bool backward = lx == Zone::below || rx == Zone::below;
          const bool left = ly == Zone::above || ry == Zone::above;
          const bool right = ly == Zone::below || ry == Zone::below;
          const bool forward = lx == Zone::above || rx == Zone::above;
          double vx = 0.0;
          double vy = 0.0;
          if (backward) {
            vx = -v;
          } else if (left && right) {
            // hold
          } else if (left || right) {
            vy = left ? v : -v;
          } else if (forward) {
            vx = v;
          }
          const std::string where = "left (" + std::to_string(static_cast<int>(lx)) + "," +
                                    std::to_string(static_cast<int>(ly)) + ") right (" +
                                    std::to_string(static_cast<int>(rx)) + "," +
                                    std::to_string(static_cast<int>(ry)) + ")";
          EXPECT_DOUBLE_EQ(r.commands.base.vx, vx) << where;
          EXPECT_DOUBLE_EQ(r.commands.base.vy, vy) << where;
          EXPECT_FALSE(r.commands.base.vx != 0.0 && r.commands.base.vy != 0.0) << where;
          EXPECT_EQ(r.explanation.base_vx.rule == Rule::eq7_conflict, !backward && left && right)
              << where;
        }
      }
    }
  }
}

TEST(Eq7, SidewaysWinsOverForward) {
  Rig rig;
  const StepResult r = rig.activate_at(Side::left, {0.75, 0.55, 0.75});
  EXPECT_EQ(r.commands.base.vx, 0.0);
  EXPECT_DOUBLE_EQ(r.commands.base.vy, 0.10);
  EXPECT_EQ(r.explanation.base_vy.rule, Rule::eq7_priority);
  EXPECT_EQ(r.explanation.base_vy.cause.boundary, Boundary::y_max);
}

TEST(Eq7, BackwardWinsOverSideways) {
  Rig rig;
  static_cast<void>(rig.activate_at(Side::left, {0.3, 0.55, 0.75}));
  const StepResult r = rig.activate_at(Side::right, {0.05, -0.2, 0.75});
  EXPECT_DOUBLE_EQ(r.commands.base.vx, -0.10);
  EXPECT_EQ(r.commands.base.vy, 0.0);
}

TEST(Eq7, OpposingSidewaysCandidatesHoldTheBase) {
  Rig rig;
  static_cast<void>(rig.activate_at(Side::left, {0.75, 0.55, 0.75}));
  const StepResult r = rig.activate_at(Side::right, {0.3, -0.55, 0.75});
  EXPECT_EQ(r.commands.base.vx, 0.0);
  EXPECT_EQ(r.commands.base.vy, 0.0);
  EXPECT_EQ(r.explanation.base_vy.rule, Rule::eq7_conflict);
  EXPECT_EQ(r.explanation.reach.active, 3);
}

TEST(Eq7, BaselineChannelTakesItsCandidatesOutOfTheChoice) {
  ChannelModes modes = all_channels(ChannelMode::coupled);
  modes.base_forward_backward = ChannelMode::baseline;
  Rig rig(with_modes(modes));
  static_cast<void>(rig.activate_at(Side::left, {0.3, 0.55, 0.75}));      // left
  const StepResult r = rig.activate_at(Side::right, {0.05, -0.2, 0.75});  // backward: off
  EXPECT_EQ(r.commands.base.vx, 0.0);
  EXPECT_DOUBLE_EQ(r.commands.base.vy, 0.10);
}

}  // namespace
}  // namespace bodyfollow::core::testing
