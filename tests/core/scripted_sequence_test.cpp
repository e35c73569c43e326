// A recorded input stream (10 Hz, modes `both`): the headset turns past the pan threshold
// and back, the left hand is activated and pushed past x_max and back, then a torso press.
// It must produce exactly this command stream and these explanation records; replaying it
// must reproduce every result bit for bit.
#include <gtest/gtest.h>

#include <vector>

#include "controller_rig.hpp"

namespace bodyfollow::core::testing {
namespace {

struct InputRow {
  double t;
  double yaw;          // headset yaw, rad (elevation fixed at the pitch offset: tilt 0)
  bool left_grip;      // left grip level
  double left_hand_x;  // left controller x in O, m (activation latches it)
  bool right_pad_up;   // right touchpad pressed up
};

const std::vector<InputRow> kRecording{
    {0.0, 0.0, false, 0.3, false},  // start
    {0.1, 0.5, false, 0.3, false},  // turning, inside the pan threshold 0.62
    {0.2, 0.7, false, 0.3, false},  // past it: the base rotates left
    {0.3, 0.4, false, 0.3, false},  // back inside
    {0.4, 0.4, true, 0.3, false},   // grip: the left arm activates at its home pose
    {0.5, 0.4, false, 0.6, false},  // hand +0.3 m: target x 0.474, inside
    {0.6, 0.4, false, 0.9, false},  // hand +0.6 m: target x 0.774 > x_max 0.70
    {0.7, 0.4, false, 0.6, false},  // back: inside
    {0.8, 0.4, false, 0.6, true},   // torso press
    {0.9, 0.4, false, 0.6, false},  // released
};

struct ExpectedRow {
  double pan;
  double wz;
  Rule wz_rule;
  double vx;
  Rule vx_rule;
  double torso_position;
  Rule torso_rule;
  ArmMode left_mode;
  double left_target_x;
  std::vector<PressEvent> presses;
};

constexpr double kHomeX = kHomeLeft.x;
const std::vector<ExpectedRow> kExpected{
    {0.0, 0.0, Rule::none, 0.0, Rule::none, 0.15, Rule::none, ArmMode::paused, kHomeX, {}},
    {0.5, 0.0, Rule::none, 0.0, Rule::none, 0.15, Rule::none, ArmMode::paused, kHomeX, {}},
    {0.7, 0.31, Rule::eq3_head_pan, 0.0, Rule::none, 0.15, Rule::none, ArmMode::paused, kHomeX, {}},
    {0.4, 0.0, Rule::none, 0.0, Rule::none, 0.15, Rule::none, ArmMode::paused, kHomeX, {}},
    {0.4,
     0.0,
     Rule::none,
     0.0,
     Rule::none,
     0.15,
     Rule::none,
     ArmMode::active,
     kHomeX,
     {{Side::left, Button::grip, PadDirection::none}}},
    {0.4, 0.0, Rule::none, 0.0, Rule::none, 0.15, Rule::none, ArmMode::active, kHomeX + 0.3, {}},
    {0.4,
     0.0,
     Rule::none,
     0.10,
     Rule::eq5_arm_reach,
     0.15,
     Rule::none,
     ArmMode::active,
     kHomeX + 0.6,
     {}},
    {0.4, 0.0, Rule::none, 0.0, Rule::none, 0.15, Rule::none, ArmMode::active, kHomeX + 0.3, {}},
    {0.4,
     0.0,
     Rule::none,
     0.0,
     Rule::none,
     0.20,
     Rule::touchpad,
     ArmMode::active,
     kHomeX + 0.3,
     {{Side::right, Button::touchpad, PadDirection::up}}},
    {0.4, 0.0, Rule::none, 0.0, Rule::none, 0.20, Rule::none, ArmMode::active, kHomeX + 0.3, {}},
};

std::vector<StepResult> play(const std::vector<InputRow>& recording) {
  Rig rig(with_modes(all_channels(ChannelMode::both)));
  std::vector<StepResult> results;
  for (const InputRow& row : recording) {
    rig.head_to(row.yaw, 0.0);
    rig.hand(Side::left).grip = row.left_grip;
    rig.hand(Side::left).X_O_C.p.x = row.left_hand_x;
    rig.hand(Side::right).touchpad = {0.0, row.right_pad_up ? 0.9 : 0.0, row.right_pad_up};
    results.push_back(rig.controller.step(rig.input, rig.robot, rig.perception, row.t));
  }
  return results;
}

TEST(ScriptedSequence, ProducesExactlyTheExpectedCommandsAndExplanations) {
  const std::vector<StepResult> results = play(kRecording);
  ASSERT_EQ(results.size(), kExpected.size());
  for (std::size_t k = 0; k < results.size(); ++k) {
    SCOPED_TRACE("tick " + std::to_string(k) + " at t = " + std::to_string(kRecording[k].t));
    const StepResult& r = results[k];
    const ExpectedRow& e = kExpected[k];
    const Commands& c = r.commands;
    EXPECT_EQ(r.status, StepStatus::ok);
    EXPECT_TRUE(c.targets_valid);
    EXPECT_NEAR(c.head.pan, e.pan, 1e-12);
    EXPECT_NEAR(c.head.tilt, 0.0, 1e-12);
    EXPECT_EQ(c.base.wz, e.wz);
    EXPECT_EQ(c.base.vx, e.vx);
    EXPECT_EQ(c.base.vy, 0.0);
    EXPECT_EQ(c.torso.velocity, 0.0);
    EXPECT_NEAR(c.torso.position, e.torso_position, 1e-15);
    EXPECT_EQ(c.arms[0].mode, e.left_mode);
    EXPECT_NEAR(c.arms[0].X_B_EE_target.p.x, e.left_target_x, 1e-12);
    EXPECT_EQ(c.arms[1].mode, ArmMode::paused);
    EXPECT_EQ(c.arms[0].gripper, GripperCommand::open);
    EXPECT_EQ(std::vector<PressEvent>(r.presses.view().begin(), r.presses.view().end()), e.presses);

    const Explanation& why = r.explanation;
    EXPECT_EQ(why.modes, all_channels(ChannelMode::both));
    EXPECT_EQ(why.head.rule, Rule::headset);
    EXPECT_EQ(why.base_wz.rule, e.wz_rule);
    EXPECT_EQ(why.base_vx.rule, e.vx_rule);
    EXPECT_EQ(why.base_vy.rule, e.vx_rule);  // the translation choice explains both axes
    EXPECT_EQ(why.torso.rule, e.torso_rule);
    EXPECT_EQ(why.arms[0].in_active_set, e.left_mode == ArmMode::active);
  }

  // The rule records carry their input values.
  const Term& pan = results[2].explanation.base_wz.cause;
  EXPECT_EQ(pan.rule, Rule::eq3_head_pan);
  EXPECT_EQ(pan.boundary, Boundary::upper);
  EXPECT_NEAR(pan.signal, 0.7, 1e-12);
  EXPECT_DOUBLE_EQ(pan.threshold, 0.62);
  EXPECT_DOUBLE_EQ(pan.value, 0.31);

  EXPECT_EQ(results[4].explanation.arms[0].transition, ArmTransition::activated);
  const Term& reach = results[6].explanation.base_vx.cause;
  EXPECT_EQ(reach.rule, Rule::eq5_arm_reach);
  EXPECT_EQ(reach.arm, Side::left);
  EXPECT_EQ(reach.boundary, Boundary::x_max);
  EXPECT_NEAR(reach.signal, kHomeX + 0.6, 1e-12);
  EXPECT_DOUBLE_EQ(reach.threshold, 0.70);
  EXPECT_DOUBLE_EQ(reach.value, 0.10);
  EXPECT_EQ(results[6].explanation.reach.active, 1);

  const CommandExplanation& torso = results[8].explanation.torso;
  EXPECT_TRUE(torso.touchpad_override);
  EXPECT_DOUBLE_EQ(torso.cause.signal, 0.9);
  EXPECT_DOUBLE_EQ(results[8].explanation.torso_terms.step, 0.05);
}

TEST(ScriptedSequence, ReplayReproducesEveryResultExactly) {
  const std::vector<StepResult> first = play(kRecording);
  const std::vector<StepResult> second = play(kRecording);
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t k = 0; k < first.size(); ++k) {
    EXPECT_EQ(first[k].commands, second[k].commands) << k;
    EXPECT_EQ(first[k].explanation, second[k].explanation) << k;
    EXPECT_EQ(first[k].presses, second[k].presses) << k;
  }
}

}  // namespace
}  // namespace bodyfollow::core::testing
