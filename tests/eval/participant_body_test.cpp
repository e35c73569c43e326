// The simulated participant's body moves against a safety layer that refuses them
// (participant_body.cpp, drive_refused): without the simulator, since the participant only
// reads the robot state and the safety report it is given, so hand-made ones are the real
// input here, not doubles. Before this rule a participant held the touchpad (or the hand past
// the region) for as long as the trial lasted while the safety layer kept the base still.
#include <gtest/gtest.h>

#include "bodyfollow/core/channel_modes.hpp"
#include "bodyfollow/core/controller_config.hpp"
#include "bodyfollow/core/safety_report.hpp"
#include "bodyfollow/eval/participant_body.hpp"
#include "bodyfollow/eval/participant_hand.hpp"
#include "bodyfollow/eval/participant_profile.hpp"

namespace bodyfollow::eval {
namespace {

struct DriveOutcome {
  bool still_driving = false;  // the body move is still in progress at the end
  int presses = 0;             // left touchpad press onsets
};

// A baseline participant asked to drive 1 m straight ahead, while the robot stays where it is
// for 60 s; the safety report either refuses the forward drive (a hand beside furniture) or
// lets it through.
DriveOutcome drive_ahead(bool refused) {
  const ParticipantProfile profile = sample_participant_profile(5);
  HumanRandom rng(5);
  const core::ControllerConfig controller;
  ParticipantBody body(profile, controller, rng);
  ParticipantHand hand(profile, rng);
  hand.set_side(core::Side::right);
  const core::ChannelModes modes = core::all_channels(core::ChannelMode::baseline);
  core::RobotState robot;
  robot.torso = 0.15;
  body.start({1.0, 0.0, 0.0}, 0.0);
  HeadNoise noise(profile, 5);
  DriveOutcome out;
  bool was_pressed = false;
  for (int k = 0; k < 6000; ++k) {
    const double t = 0.01 * k;
    core::OperatorInput input;
    body.write(t, input, noise);
    const bool pressed = input.hands[core::index(core::Side::left)].touchpad.pressed;
    if (pressed && !was_pressed) ++out.presses;
    was_pressed = pressed;
    core::SafetyReport safety;
    safety.base.requested.vx = pressed ? controller.base.translation_speed_slow : 0.0;
    safety.base.commanded.vx = refused ? 0.0 : safety.base.requested.vx;
    safety.blocks.forward = refused;
    body.begin_tick(t, robot, &safety, modes, hand);
  }
  out.still_driving = body.busy();
  return out;
}

TEST(ParticipantBody, ARefusedDriveEndsAfterAFewTriesInsteadOfPressingForever) {
  const DriveOutcome refused = drive_ahead(true);
  EXPECT_FALSE(refused.still_driving);
  EXPECT_GE(refused.presses, 2);  // it tried again (after moving the hand in) before stopping
  EXPECT_LE(refused.presses, 5);
}

TEST(ParticipantBody, ADriveTheSafetyLayerLetsThroughKeepsGoing) {
  // The same robot that does not move, but nothing refused: the participant keeps driving
  // (they do not give up on a slow robot, only on one the display shows held).
  const DriveOutcome free = drive_ahead(false);
  EXPECT_TRUE(free.still_driving);
  EXPECT_GE(free.presses, 5);
}

// A coupled-control participant asked to drive 1 m ahead by holding the hand past the region,
// while the safety layer shows the operating arm's elbow red (the arm held) the whole time.
int elbow_alerted_pushes(bool alert) {
  const ParticipantProfile profile = sample_participant_profile(9);
  HumanRandom rng(9);
  const core::ControllerConfig controller;
  ParticipantBody body(profile, controller, rng);
  ParticipantHand hand(profile, rng);
  hand.set_side(core::Side::right);
  const core::ChannelModes modes = core::all_channels(core::ChannelMode::coupled);
  core::RobotState robot;
  robot.torso = 0.15;
  body.start({1.0, 0.0, 0.0}, 0.0);
  HeadNoise noise(profile, 9);
  int pushes = 0;
  bool was_pushing = false;
  for (int k = 0; k < 6000; ++k) {
    const double t = 0.01 * k;
    core::OperatorInput input;
    body.write(t, input, noise);
    hand.write(t, robot, {}, input.hands[core::index(core::Side::right)]);
    const bool pushing = body.motion() == "push";
    if (pushing && !was_pushing) ++pushes;
    was_pushing = pushing;
    core::SafetyReport safety;
    safety.alerts.elbow[core::index(core::Side::right)] = alert;
    body.begin_tick(t, robot, &safety, modes, hand);
  }
  EXPECT_EQ(body.busy(), !alert);
  return pushes;
}

TEST(ParticipantBody, PushesEndedByAnElbowAlertStopAfterAFewTries) {
  // Before the limit a participant pushed, saw the red elbow, pulled back and pushed again
  // for as long as the trial lasted.
  const int alerted = elbow_alerted_pushes(true);
  EXPECT_GE(alerted, 2);
  EXPECT_LE(alerted, 4);
  EXPECT_GE(elbow_alerted_pushes(false), 1);  // without the alert the push goes on
}

struct TurnOutcome {
  bool still_turning = false;  // the body move is still in progress at the end
  int turns = 0;               // turn onsets (right touchpad presses or deliberate gazes)
};

// A participant asked to turn a quarter left on the spot, in the middle of a room too small to
// turn in freely (walls 0.6 m away on every side, so no spot nearby has more room), while the
// robot stays where it is for 60 s; the safety report either holds the turn (the base filter
// lets none of it through) or lets it through.
TurnOutcome turn_in_place(core::ChannelMode mode, bool refused) {
  const ParticipantProfile profile = sample_participant_profile(7);
  HumanRandom rng(7);
  const core::ControllerConfig controller;
  ParticipantBody body(profile, controller, rng);
  body.set_furniture({Footprint{-1.0, -1.0, -0.6, 1.0}, Footprint{0.6, -1.0, 1.0, 1.0},
                      Footprint{-1.0, -1.0, 1.0, -0.6}, Footprint{-1.0, 0.6, 1.0, 1.0}});
  ParticipantHand hand(profile, rng);
  hand.set_side(core::Side::right);
  const core::ChannelModes modes = core::all_channels(mode);
  core::RobotState robot;
  robot.torso = 0.15;
  body.start({0.0, 0.0, 1.57}, 0.0);
  HeadNoise noise(profile, 7);
  TurnOutcome out;
  bool was_turning = false;
  for (int k = 0; k < 6000; ++k) {
    const double t = 0.01 * k;
    core::OperatorInput input;
    body.write(t, input, noise);
    const bool turning = mode == core::ChannelMode::baseline
                             ? input.hands[core::index(core::Side::right)].touchpad.pressed
                             : body.motion() == "gaze_turn";
    if (turning && !was_turning) ++out.turns;
    was_turning = turning;
    core::SafetyReport safety;
    safety.base.requested.wz = turning ? controller.base.rotation_speed_slow : 0.0;
    safety.base.commanded.wz = refused ? 0.0 : safety.base.requested.wz;
    body.begin_tick(t, robot, &safety, modes, hand);
  }
  out.still_turning = body.busy();
  return out;
}

TEST(ParticipantBody, ARefusedTurnWithNowhereRoomierEndsInsteadOfTurningForever) {
  for (const core::ChannelMode mode : {core::ChannelMode::baseline, core::ChannelMode::coupled}) {
    const TurnOutcome refused = turn_in_place(mode, true);
    EXPECT_FALSE(refused.still_turning) << core::kChannelModeNames[static_cast<std::size_t>(mode)];
    EXPECT_EQ(refused.turns, 1) << core::kChannelModeNames[static_cast<std::size_t>(mode)];
  }
}

TEST(ParticipantBody, ATurnTheSafetyLayerLetsThroughKeepsGoing) {
  // The robot does not turn (it stays put in this test) but nothing is refused: the
  // participant keeps at it, as with a slow robot.
  for (const core::ChannelMode mode : {core::ChannelMode::baseline, core::ChannelMode::coupled}) {
    const TurnOutcome free = turn_in_place(mode, false);
    EXPECT_TRUE(free.still_turning) << core::kChannelModeNames[static_cast<std::size_t>(mode)];
    EXPECT_GE(free.turns, 1) << core::kChannelModeNames[static_cast<std::size_t>(mode)];
  }
}

}  // namespace
}  // namespace bodyfollow::eval
