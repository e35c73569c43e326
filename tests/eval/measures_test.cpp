// compute_measures on a synthetic session whose events are placed by hand: every measure
// must come out exactly as computed by hand below (ticks 0.25 s apart, so every sum is exact).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "bodyfollow/eval/measures.hpp"

namespace bodyfollow::eval {
namespace {

using core::Rule;
using core::Side;

constexpr double kDt = 0.25;
constexpr int kTicks = 20;

// Arm configurations: far from every limit; joint 1 at -1.1 (0.078 rad above its lower limit
// -1.178, inside the 0.1 rad margin); joint 6 at 0 (joints 5 and 7 aligned: a wrist
// singularity).
constexpr core::ArmJoints kFree{0.2, 0.2, 1.5, 1.0, 0.0, 0.8, 0.0};
constexpr core::ArmJoints kNear{-1.1, 0.2, 1.5, 1.0, 0.0, 0.8, 0.0};
constexpr core::ArmJoints kSingular{0.2, 0.2, 1.5, 1.0, 0.0, 0.0, 0.0};
constexpr core::ArmJoints kNearAndSingular{-1.1, 0.2, 1.5, 1.0, 0.0, 0.0, 0.0};

const ArmModel& arm_model() {
  static const kinematics::RobotModel model = kinematics::RobotModel::from_urdf_file(
      std::string(BODYFOLLOW_SOURCE_DIR) + "/models/tiago_dual_omni/tiago_dual_omni.urdf");
  static const ArmModel arms(model);
  return arms;
}

config::MeasuresConfig test_config() {
  config::MeasuresConfig c;
  c.manipulation_region_radius = 0.3;
  c.joint_limit_margin = 0.1;
  c.singularity_condition = 1000.0;
  return c;
}

SessionMeta meta() {
  SessionMeta m;
  m.objects = {{"cup", {2.0, 0.0, 1.0}, {0.2, 0.2, 0.2}}, {"cloth", {5.0, 5.0, 1.0}, {}}};
  return m;
}

void press(TickRecord& r, Side side, core::Button button,
           core::PadDirection d = core::PadDirection::none) {
  r.result.presses.push({side, button, d});
}

std::vector<TickRecord> synthetic_session() {
  std::vector<TickRecord> rs(kTicks);
  for (int k = 0; k < kTicks; ++k) {
    TickRecord& r = rs[static_cast<std::size_t>(k)];
    r.t = 10.0 + kDt * k;  // any origin
    r.scene.object_count = 2;
    r.scene.p_W_O[0] = {1.0, 0.0, 1.0};
    r.scene.p_W_O[1] = {10.0, 10.0, 10.0};
    r.scene.p_W_EE[0] = {0.0, 0.0, 1.0};
    r.scene.p_W_EE[1] = {10.0, 10.0, 10.0};
    r.robot.arms[0].q = kFree;
    r.robot.arms[1].q = kNear;  // the right arm is near a limit all session: one event
  }
  auto at = [&](int k) -> TickRecord& { return rs[static_cast<std::size_t>(k)]; };
  using core::Button;
  using core::PadDirection;

  // Left end effector towards the cup at (1, 0, 1): inside at 3, out at 4, inside 5..6.
  at(3).scene.p_W_EE[0] = {0.8, 0.0, 1.0};
  at(4).scene.p_W_EE[0] = {0.5, 0.0, 1.0};
  at(5).scene.p_W_EE[0] = {0.75, 0.0, 1.0};
  at(6).scene.p_W_EE[0] = {0.9, 0.0, 1.0};
  at(6).scene.push({TaskEventKind::grasp, Side::left, 0});  // entered at 5: 0.25 s
  // Carrying it to its target centre (2, 0, 1): inside from 8, placed at 10.
  const std::vector<double> carry_x{1.2, 1.75, 1.9, 2.0};
  for (int k = 7; k < kTicks; ++k) {
    const double x = k - 7 < 4 ? carry_x[static_cast<std::size_t>(k - 7)] : 2.0;
    at(k).scene.p_W_EE[0] = {x, 0.0, 1.0};
    at(k).scene.p_W_O[0] = at(k).scene.p_W_EE[0];
  }
  at(10).scene.push({TaskEventKind::release, Side::left, 0});
  at(10).scene.push({TaskEventKind::place, Side::left, 0});  // entered at 8: 0.5 s
  // A place with the right end effector nowhere near the cloth's target: no time.
  at(12).scene.push({TaskEventKind::place, Side::right, 1});
  at(15).scene.push({TaskEventKind::task_complete, Side::left, kNoObject});

  // Presses: 6 in all.
  press(at(1), Side::left, Button::grip);
  press(at(2), Side::left, Button::touchpad, PadDirection::up_left);  // F and S
  press(at(2), Side::right, Button::touchpad, PadDirection::down);    // D
  press(at(3), Side::right, Button::trigger);
  press(at(3), Side::right, Button::touchpad, PadDirection::right);  // R
  press(at(4), Side::left, Button::touchpad, PadDirection::none);    // dead zone

  // Who drove which channel.
  auto drive = [](core::CommandExplanation& why, Rule rule, double value) {
    why.rule = rule;
    why.value = value;
  };
  for (int k = 2; k <= 4; ++k) {
    drive(at(k).result.explanation.base_vx, Rule::eq5_arm_reach, 0.1);
    at(k).result.commands.base.vx = 0.1;
  }
  drive(at(5).result.explanation.base_vx, Rule::eq7_priority, -0.1);
  at(5).result.commands.base.vx = -0.1;
  for (int k = 6; k <= 7; ++k) {
    drive(at(k).result.explanation.base_vx, Rule::touchpad, 0.2);
    at(k).result.commands.base.vx = 0.2;
  }
  drive(at(8).result.explanation.base_vy, Rule::eq5_arm_reach, -0.05);
  at(8).result.commands.base.vy = -0.05;
  drive(at(8).result.explanation.base_wz, Rule::eq3_head_pan, 0.3);
  at(8).result.commands.base.wz = 0.3;
  drive(at(9).result.explanation.base_vy, Rule::touchpad, 0.1);
  at(9).result.commands.base.vy = 0.1;
  drive(at(9).result.explanation.base_wz, Rule::touchpad, -0.2);
  at(9).result.commands.base.wz = -0.2;
  for (int k = 10; k <= 11; ++k) {
    drive(at(k).result.explanation.torso, Rule::eq2_head_tilt, 0.05);
    at(k).result.commands.torso.velocity = 0.05;
  }
  drive(at(12).result.explanation.torso, Rule::eq6_torso_sum, -0.05);
  at(12).result.commands.torso.velocity = -0.05;
  // A rejected tick counts for nothing, whatever its record says.
  at(13).result.status = core::StepStatus::rejected_non_finite;
  drive(at(13).result.explanation.torso, Rule::eq4_arm_height, 0.05);
  at(13).result.commands.torso.velocity = 0.05;
  // Baseline torso: the pad holds the channel (steps on the edge, velocity 0).
  drive(at(14).result.explanation.torso, Rule::touchpad, 0.05);
  at(14).result.explanation.torso.cause.signal = 0.9;
  drive(at(15).result.explanation.torso, Rule::touchpad, 0.0);
  at(15).result.explanation.torso.cause.signal = -0.9;
  at(15).result.explanation.torso.blocked = true;  // blocked: nothing moved
  drive(at(16).result.explanation.torso, Rule::touchpad, 0.0);
  at(16).result.explanation.torso.cause.signal = -0.8;
  drive(at(17).result.explanation.base_vx, Rule::eq7_conflict, 0.0);   // the base holds
  drive(at(19).result.explanation.base_vx, Rule::eq5_arm_reach, 0.1);  // last tick: no time
  at(19).result.commands.base.vx = 0.1;

  // Left arm: near a limit at 2-3, 5-7 and 13; singular at 10-11 and 13.
  for (const int k : {2, 3, 5, 6, 7}) at(k).robot.arms[0].q = kNear;
  for (const int k : {10, 11}) at(k).robot.arms[0].q = kSingular;
  at(13).robot.arms[0].q = kNearAndSingular;
  return rs;
}

TEST(Measures, TheArmConfigurationsAreWhatTheTestAssumes) {
  const ArmModel& arms = arm_model();
  EXPECT_FALSE(arms.near_limit(Side::left, kFree, 0.1));
  EXPECT_TRUE(arms.near_limit(Side::left, kNear, 0.1));
  EXPECT_FALSE(arms.near_limit(Side::left, kSingular, 0.1));
  EXPECT_LT(arms.condition(Side::left, kFree), 1000.0);
  EXPECT_LT(arms.condition(Side::left, kNear), 1000.0);
  EXPECT_GT(arms.condition(Side::left, kSingular), 1000.0);
  EXPECT_LT(arms.condition(Side::right, kNear), 1000.0);
}

TEST(Measures, ASyntheticSessionGivesTheHandComputedMeasures) {
  const std::vector<TickRecord> records = synthetic_session();
  const Measures m = compute_measures(meta(), records, test_config(), arm_model());

  EXPECT_EQ(m.ticks, 20u);
  EXPECT_EQ(m.duration, 4.75);
  EXPECT_TRUE(m.completed);
  EXPECT_EQ(m.completion_time, 3.75);  // task_complete at tick 15

  ASSERT_EQ(m.actions.size(), 3u);
  EXPECT_EQ(m.actions[0].kind, TaskEventKind::grasp);
  EXPECT_EQ(m.actions[0].object, 0);
  EXPECT_EQ(m.actions[0].t_event, 1.5);
  EXPECT_EQ(m.actions[0].t_enter, 1.25);
  EXPECT_EQ(m.actions[0].duration, 0.25);
  EXPECT_EQ(m.actions[1].kind, TaskEventKind::place);
  EXPECT_EQ(m.actions[1].t_event, 2.5);
  EXPECT_EQ(m.actions[1].t_enter, 2.0);
  EXPECT_EQ(m.actions[1].duration, 0.5);
  EXPECT_EQ(m.actions[2].kind, TaskEventKind::place);
  EXPECT_EQ(m.actions[2].arm, Side::right);
  EXPECT_TRUE(std::isnan(m.actions[2].duration));

  EXPECT_EQ(m.presses.total, 6);
  const std::array<int, 4> left{1, 0, 0, 2};  // grip, menu, trigger, touchpad
  const std::array<int, 4> right{0, 0, 1, 2};
  EXPECT_EQ(m.presses.by_button[0], left);
  EXPECT_EQ(m.presses.by_button[1], right);
  const std::array<int, kDirectionCount> by_direction{1, 0, 1, 1, 0, 1};  // F B S R U D
  EXPECT_EQ(m.presses.by_direction, by_direction);

  EXPECT_EQ(m.arms[0].joint_limit_events, 3);  // rising at 2, 5, 13
  EXPECT_EQ(m.arms[0].singularity_events, 2);  // rising at 10, 13
  EXPECT_GT(m.arms[0].max_condition, 1000.0);
  EXPECT_EQ(m.arms[1].joint_limit_events, 1);  // near from the first tick on
  EXPECT_EQ(m.arms[1].singularity_events, 0);

  const DirectionSeconds coupled{0.75, 0.25, 0.25, 0.25, 0.5, 0.25};
  const DirectionSeconds touchpad{0.5, 0.0, 0.25, 0.25, 0.25, 0.25};
  EXPECT_EQ(m.coupled, coupled);
  EXPECT_EQ(m.touchpad, touchpad);

  const auto columns = summary_columns(m);
  auto column = [&](const std::string& name) {
    for (const auto& [n, v] : columns) {
      if (n == name) return v;
    }
    return std::string("<missing>");
  };
  EXPECT_EQ(column("mean_grasp_time_s"), "0.25");
  EXPECT_EQ(column("mean_place_time_s"), "0.5");  // the untimed place is left out
  EXPECT_EQ(column("places"), "2");
  EXPECT_EQ(column("coupled_F_s"), "0.75");
  EXPECT_EQ(column("presses_touchpad_D"), "1");
}

TEST(Measures, AnUnfinishedSessionHasNoCompletionTime) {
  std::vector<TickRecord> records = synthetic_session();
  records.resize(12);
  const Measures m = compute_measures(meta(), records, test_config(), arm_model());
  EXPECT_FALSE(m.completed);
  EXPECT_TRUE(std::isnan(m.completion_time));
  EXPECT_EQ(m.actions.size(), 2u);
}

}  // namespace
}  // namespace bodyfollow::eval
