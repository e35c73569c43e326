// The simulated participant's body moves against a safety layer that refuses them
// (participant_body.cpp, drive_refused): without the simulator, since the participant only
// reads the robot state and the safety report it is given, so hand-made ones are the real
// input here, not doubles. Before this rule a participant held the touchpad (or the hand past
// the region) for as long as the trial lasted while the safety layer kept the base still.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "bodyfollow/core/channel_modes.hpp"
#include "bodyfollow/core/controller.hpp"
#include "bodyfollow/core/controller_config.hpp"
#include "bodyfollow/core/safety_report.hpp"
#include "bodyfollow/eval/participant_body.hpp"
#include "bodyfollow/eval/participant_hand.hpp"
#include "bodyfollow/eval/participant_profile.hpp"
#include "ideal_robot.hpp"

namespace bodyfollow::eval {
namespace {

const core::ControllerConfig kController;

// A participant's body and right hand (profile `seed`) beside a robot that stands with its
// torso at 0.15 m; write() is one tick of their devices.
struct BodyRig {
  explicit BodyRig(std::uint64_t seed)
      : profile(sample_participant_profile(seed)),
        rng(seed),
        body(profile, kController, rng),
        hand(profile, rng),
        noise(profile, seed) {
    hand.set_side(core::Side::right);
    robot.torso = 0.15;
  }
  core::OperatorInput write(double t) {
    core::OperatorInput input;
    body.write(t, input, noise);
    hand.write(t, robot, {}, input.hands[core::index(core::Side::right)]);
    return input;
  }
  ParticipantProfile profile;
  HumanRandom rng;
  ParticipantBody body;
  ParticipantHand hand;
  HeadNoise noise;
  core::RobotState robot;
};

// What a 60 s run at 100 Hz showed: how often the watched action began, and whether the body
// move was still in progress at the end.
struct Outcome {
  int onsets = 0;
  bool still_busy = false;
};

// A participant (profile `seed`, the right hand operating, every channel in `mode`) asked to
// move the body to `goal` among `furniture`, while the robot stays where it is. Each tick
// `on(input, body)` says whether the watched action is on, and `report(on, safety)` fills the
// safety report the participant sees.
// `move(t, robot)` moves the robot each tick (by itself, whatever the participant does).
template <class On, class Report, class Move>
Outcome run_against_a_robot(std::uint64_t seed, core::ChannelMode mode,
                            const std::array<double, 3>& goal, std::vector<Footprint> furniture,
                            On on, Report report, Move move) {
  BodyRig r(seed);
  r.body.set_furniture(std::move(furniture));
  const core::ChannelModes modes = core::all_channels(mode);
  r.body.start(goal, 0.0);
  Outcome out;
  bool was_on = false;
  for (int k = 0; k < 6000; ++k) {
    const double t = 0.01 * k;
    const core::OperatorInput input = r.write(t);
    const bool is_on = on(input, r.body);
    if (is_on && !was_on) ++out.onsets;
    was_on = is_on;
    core::SafetyReport safety;
    report(is_on, safety);
    move(t, r.robot);
    r.body.begin_tick(t, r.robot, &safety, modes, r.hand);
  }
  out.still_busy = r.body.busy();
  return out;
}

template <class On, class Report>
Outcome run_against_a_still_robot(std::uint64_t seed, core::ChannelMode mode,
                                  const std::array<double, 3>& goal,
                                  std::vector<Footprint> furniture, On on, Report report) {
  return run_against_a_robot(seed, mode, goal, std::move(furniture), on, report,
                             [](double, core::RobotState&) {});
}

// How the robot answers a baseline drive: the safety layer refuses it (a hand beside
// furniture), or lets it through and the robot follows, or lets it through and the robot
// stays put all the same (held by something the safety layer does not watch).
enum class Answer { refused, followed, held_unseen };

// A baseline participant asked to drive 3 m straight ahead against a robot that answers so.
// Counts left-pad presses.
Outcome drive_ahead(Answer answer) {
  bool pressed_now = false;
  return run_against_a_robot(
      5, core::ChannelMode::baseline, {3.0, 0.0, 0.0}, {},
      [](const core::OperatorInput& input, const ParticipantBody&) {
        return input.hands[core::index(core::Side::left)].touchpad.pressed;
      },
      [answer, &pressed_now](bool pressed, core::SafetyReport& safety) {
        pressed_now = pressed;
        const bool refused = answer == Answer::refused;
        safety.base.requested.vx = pressed ? kController.base.translation_speed_slow : 0.0;
        safety.base.commanded.vx = refused ? 0.0 : safety.base.requested.vx;
        safety.blocks.forward = refused;
      },
      [answer, &pressed_now](double, core::RobotState& robot) {
        if (answer == Answer::followed && pressed_now) {
          robot.odometry.x += kController.base.translation_speed_slow * 0.01;
        }
      });
}

TEST(ParticipantBody, ARefusedDriveEndsAfterAFewTriesInsteadOfPressingForever) {
  const Outcome refused = drive_ahead(Answer::refused);
  EXPECT_FALSE(refused.still_busy);
  EXPECT_GE(refused.onsets, 2);  // it tried again (after moving the hand in) before stopping
  EXPECT_LE(refused.onsets, 5);
}

TEST(ParticipantBody, ADriveTheRobotFollowsKeepsGoing) {
  // Let through and followed at the slow speed: the participant keeps driving the whole
  // minute (3 m at 0.03 m/s takes longer).
  const Outcome free = drive_ahead(Answer::followed);
  EXPECT_TRUE(free.still_busy);
  EXPECT_GE(free.onsets, 5);
}

TEST(ParticipantBody, ADriveTheRobotDoesNotFollowIsRefusedThoughLetThrough) {
  // Let through, but the base stays put: the display shows a robot that does not move, and
  // the person treats the drive as refused. Traced before the rule: a coupled push held the
  // hand in between two shelf boards and the base crept 0.1 m in 150 s.
  const Outcome held = drive_ahead(Answer::held_unseen);
  EXPECT_FALSE(held.still_busy);
  EXPECT_GE(held.onsets, 2);
  EXPECT_LE(held.onsets, 5);
}

// A coupled-control participant asked to drive 1 m ahead by holding the hand past the region,
// while the safety layer shows the operating arm's elbow red (the arm held) the whole time, or
// not at all. Counts pushes.
Outcome push_ahead(bool elbow_alert) {
  return run_against_a_still_robot(
      9, core::ChannelMode::coupled, {1.0, 0.0, 0.0}, {},
      [](const core::OperatorInput&, const ParticipantBody& body) {
        return body.motion() == "push";
      },
      [elbow_alert](bool, core::SafetyReport& safety) {
        safety.alerts.elbow[core::index(core::Side::right)] = elbow_alert;
      });
}

TEST(ParticipantBody, PushesEndedByAnElbowAlertStopAfterAFewTries) {
  // Before the limit a participant pushed, saw the red elbow, pulled back and pushed again
  // for as long as the trial lasted.
  const Outcome alerted = push_ahead(true);
  EXPECT_FALSE(alerted.still_busy);
  EXPECT_GE(alerted.onsets, 2);
  EXPECT_LE(alerted.onsets, 4);
  const Outcome free = push_ahead(false);  // without the alert the push goes on
  EXPECT_TRUE(free.still_busy);
  EXPECT_GE(free.onsets, 1);
}

// A room too small to turn in freely: walls 0.6 m away on every side, so no spot nearby has
// more room.
std::vector<Footprint> cramped_room() {
  return {Footprint{-1.0, -1.0, -0.6, 1.0}, Footprint{0.6, -1.0, 1.0, 1.0},
          Footprint{-1.0, -1.0, 1.0, -0.6}, Footprint{-1.0, 0.6, 1.0, 1.0}};
}

// A participant asked to turn a quarter left on the spot, in the middle of the cramped room;
// the safety report either holds the turn (the base filter lets none of it through) or lets
// it through. Counts turn onsets (right-pad presses or deliberate gazes).
Outcome turn_in_place(core::ChannelMode mode, bool refused) {
  return run_against_a_still_robot(
      7, mode, {0.0, 0.0, 1.57}, cramped_room(),
      [mode](const core::OperatorInput& input, const ParticipantBody& body) {
        return mode == core::ChannelMode::baseline
                   ? input.hands[core::index(core::Side::right)].touchpad.pressed
                   : body.motion() == "gaze_turn";
      },
      [refused](bool turning, core::SafetyReport& safety) {
        safety.base.requested.wz = turning ? kController.base.rotation_speed_slow : 0.0;
        safety.base.commanded.wz = refused ? 0.0 : safety.base.requested.wz;
      });
}

TEST(ParticipantBody, ARefusedTurnWithNowhereRoomierEndsInsteadOfTurningForever) {
  for (const core::ChannelMode mode : {core::ChannelMode::baseline, core::ChannelMode::coupled}) {
    const Outcome refused = turn_in_place(mode, true);
    EXPECT_FALSE(refused.still_busy) << core::kChannelModeNames[static_cast<std::size_t>(mode)];
    EXPECT_EQ(refused.onsets, 1) << core::kChannelModeNames[static_cast<std::size_t>(mode)];
  }
}

TEST(ParticipantBody, ATurnTheSafetyLayerLetsThroughKeepsGoing) {
  // The robot does not turn (it stays put in this test) but nothing is refused: the
  // participant keeps at it, as with a slow robot.
  for (const core::ChannelMode mode : {core::ChannelMode::baseline, core::ChannelMode::coupled}) {
    const Outcome free = turn_in_place(mode, false);
    EXPECT_TRUE(free.still_busy) << core::kChannelModeNames[static_cast<std::size_t>(mode)];
    EXPECT_GE(free.onsets, 1) << core::kChannelModeNames[static_cast<std::size_t>(mode)];
  }
}

// Asked to stand 0.2 m ahead, turned a quarter left, in the cramped room, where every turn is
// held: after the refused turn the participant drives to the stand as the base is turned (and
// tries the turn there). Before, they stood where they were at once: beside the high table, a
// participant began the cloth's place 1.4 m from it. Counts drive onsets.
TEST(ParticipantBody, ARefusedTurnWithNowhereRoomierDrivesToTheStandFirst) {
  for (const core::ChannelMode mode : {core::ChannelMode::baseline, core::ChannelMode::coupled}) {
    const Outcome drive = run_against_a_still_robot(
        7, mode, {0.2, 0.0, 1.57}, cramped_room(),
        [mode](const core::OperatorInput& input, const ParticipantBody& body) {
          return mode == core::ChannelMode::baseline
                     ? input.hands[core::index(core::Side::left)].touchpad.pressed
                     : body.motion() == "push";
        },
        [](bool, core::SafetyReport& safety) {
          safety.base.requested.wz = kController.base.rotation_speed_slow;
          safety.base.commanded.wz = 0.0;
        });
    EXPECT_GE(drive.onsets, 1) << core::kChannelModeNames[static_cast<std::size_t>(mode)];
    EXPECT_TRUE(drive.still_busy) << core::kChannelModeNames[static_cast<std::size_t>(mode)];
  }
}

TEST(ParticipantBody, ABaseThatMovesWithoutGettingNearerIsGivenUp) {
  // The base goes 5 cm forward and back every 2 s whatever is pressed, as pushes the safety
  // layer slows and deflects did beside the wall organizer for 90 s of a Phase II trial.
  // After 0.3 m of such travel the person stands where the robot is.
  const auto pressed = [](const core::OperatorInput& input, const ParticipantBody&) {
    return input.hands[core::index(core::Side::left)].touchpad.pressed;
  };
  const auto let_through = [](bool on, core::SafetyReport& safety) {
    safety.base.requested.vx = on ? kController.base.translation_speed_slow : 0.0;
    safety.base.commanded.vx = safety.base.requested.vx;
  };
  const Outcome wandering =
      run_against_a_robot(5, core::ChannelMode::baseline, {1.0, 0.0, 0.0}, {}, pressed, let_through,
                          [](double t, core::RobotState& robot) {
                            robot.odometry.x = 0.025 * (1.0 - std::cos(3.141592653589793 * t));
                          });
  EXPECT_FALSE(wandering.still_busy);
  // The same drive with a robot that creeps steadily nearer (1 cm/s) goes on.
  const Outcome creeping =
      run_against_a_robot(5, core::ChannelMode::baseline, {1.0, 0.0, 0.0}, {}, pressed, let_through,
                          [](double t, core::RobotState& robot) { robot.odometry.x = 0.01 * t; });
  EXPECT_TRUE(creeping.still_busy);
}

// The cleaning scene's furniture near its middle (x_min, y_min, x_max, y_max): the high
// table, the low table, the wall organizer and the shelf.
std::vector<Footprint> cleaning_middle() {
  return {Footprint{0.6, -0.45, 1.2, 0.45}, Footprint{-0.45, 0.85, 0.45, 1.45},
          Footprint{-1.3, -0.25, -1.0, 0.25}, Footprint{-0.435, -1.415, 0.435, -1.0}};
}

// One 10 ms tick of the robot as the controller moves it under the baseline touchpads at the
// slow speeds (left pad: translation, right pad: rotation). `slide`: a drive instead moves the
// base sideways in W, to and fro every 2 s, and never nearer (as the safety layer's slide
// along furniture deflected drives beside the wall organizer, below).
void follow_the_pads(const core::OperatorInput& input, core::RobotState& robot, bool slide = false,
                     double t = 0.0) {
  const core::Touchpad& drive = input.hands[core::index(core::Side::left)].touchpad;
  const core::Touchpad& turn = input.hands[core::index(core::Side::right)].touchpad;
  const double v = kController.base.translation_speed_slow * 0.01;
  core::BaseOdometry& base = robot.odometry;
  if (slide) {
    if (drive.pressed) base.y += (std::fmod(t, 4.0) < 2.0 ? v : -v);
  } else {
    const double vx = drive.pressed ? v * drive.y : 0.0, vy = drive.pressed ? -v * drive.x : 0.0;
    base.x += vx * std::cos(base.yaw) - vy * std::sin(base.yaw);
    base.y += vx * std::sin(base.yaw) + vy * std::cos(base.yaw);
  }
  if (turn.pressed) base.yaw -= kController.base.rotation_speed_slow * 0.01 * turn.x;
}

TEST(ParticipantBody, TheApproachAfterADetourIsJudgedFromTheDetour) {
  // Traced (seed 3, participant 4): beside the high table, too near it to turn, asked to stand
  // a quarter turn round 0.13 m away (bottle_2's stand at the low table). The participant backs
  // into the open, turns there and drives to the stand one axis at a time. The first axis took
  // 0.3 m without coming nearer than the stand had been before the detour, and the body move
  // was given up 0.19 m short. The robot here follows the baseline touchpads.
  core::OperatorInput last;
  BodyRig r(5);
  r.body.set_furniture(cleaning_middle());
  r.robot.odometry = {.x = 0.0, .y = 0.24, .yaw = 0.74};
  const std::array<double, 3> stand{0.125, 0.25, 1.5708};
  r.body.start(stand, 0.0);
  const core::ChannelModes modes = core::all_channels(core::ChannelMode::baseline);
  double farthest = 0.0;
  for (int k = 0; k < 12000 && r.body.busy(); ++k) {
    const double t = 0.01 * k;
    last = r.write(t);
    core::SafetyReport safety;
    safety.speed.mode = core::BaseSpeedMode::slow;
    follow_the_pads(last, r.robot);
    r.body.begin_tick(t, r.robot, &safety, modes, r.hand);
    farthest = std::max(farthest,
                        std::hypot(r.robot.odometry.x - stand[0], r.robot.odometry.y - stand[1]));
  }
  EXPECT_GT(farthest, 0.3) << "the detour should lead away from the stand";
  EXPECT_FALSE(r.body.busy());
  EXPECT_LT(std::hypot(r.robot.odometry.x - stand[0], r.robot.odometry.y - stand[1]), 0.1)
      << "stood at " << r.robot.odometry.x << ", " << r.robot.odometry.y;
}

// Whether a coupled-control participant carrying in the right hand, asked to stand to its left
// (a sideways push would hold the loaded hand past the region's far edge, across the body),
// turns to face the way there first.
bool faces_the_way(std::vector<Footprint> furniture, const core::BaseOdometry& from,
                   const std::array<double, 3>& stand) {
  BodyRig r(5);
  r.body.set_furniture(std::move(furniture));
  r.body.set_carrying(true);
  r.robot.odometry = from;
  r.body.start(stand, 0.0);
  const core::ChannelModes modes = core::all_channels(core::ChannelMode::coupled);
  for (int k = 0; k < 500; ++k) {
    const double t = 0.01 * k;
    (void)r.write(t);
    core::SafetyReport safety;
    safety.speed.mode = core::BaseSpeedMode::slow;
    r.body.begin_tick(t, r.robot, &safety, modes, r.hand);
    if (r.body.heading()) return true;
  }
  return false;
}

TEST(ParticipantBody, TheWayIsFacedOnlyToAStandWhereTheBaseCanTurnBack) {
  // Traced (seed 1, participants 6 and 10; mirrored here for the right hand): in the open,
  // asked to stand 0.47 m away at the wall organizer, to the side of the free hand. The
  // participant faced the way and drove there; beside the organizer and the low table the
  // base could not turn back to face the organizer (every turn there was held), the bottle
  // was put in reaching sideways, and it fell.
  const core::BaseOdometry open{.x = -0.17, .y = 0.04, .yaw = 3.14159};
  const std::array<double, 3> organizer_stand{-0.41, -0.36, 3.14159};
  EXPECT_FALSE(faces_the_way(cleaning_middle(), open, organizer_stand));
  // The same move in an empty room: face the way, drive forward, turn at the stand.
  EXPECT_TRUE(faces_the_way({}, open, organizer_stand));
}

TEST(ParticipantBody, AWayFacedThatComesNoNearerEndsTurnedToTheStandsHeading) {
  // Asked to stand 1 m behind, the participant turns to face the way and drives; the drive
  // slides the base to and fro and never nearer, and after 0.3 m of it the body move is given
  // up. Facing the way, the person then turns to what the stand faces before reaching from
  // there. Before, they reached from where they were, turned half round from the stand.
  core::OperatorInput last;
  BodyRig r(5);
  const std::array<double, 3> behind{-1.0, 0.0, 0.0};
  r.body.start(behind, 0.0);
  const core::ChannelModes modes = core::all_channels(core::ChannelMode::baseline);
  bool faced_the_way = false;
  int k = 0;
  for (; k < 12000 && r.body.busy(); ++k) {
    const double t = 0.01 * k;
    last = r.write(t);
    core::SafetyReport safety;
    safety.speed.mode = core::BaseSpeedMode::slow;
    follow_the_pads(last, r.robot, true, t);
    r.body.begin_tick(t, r.robot, &safety, modes, r.hand);
    faced_the_way = faced_the_way || std::abs(std::remainder(r.robot.odometry.yaw, 6.28319)) > 3.0;
  }
  EXPECT_TRUE(faced_the_way);
  EXPECT_FALSE(r.body.busy()) << "still busy after " << 0.01 * k << " s";
  EXPECT_GT(std::hypot(r.robot.odometry.x - behind[0], r.robot.odometry.y - behind[1]), 0.9)
      << "the drive should not have got nearer";
  EXPECT_LT(std::abs(std::remainder(r.robot.odometry.yaw, 6.28319)), 0.15)
      << "yaw " << r.robot.odometry.yaw;
}

// A coupled-control participant asked to raise the torso by `raise` (the hand's comfortable
// band that much higher), by holding the hand above the region's top (eq. 6), while the robot
// stays where it is. How long the lift push lasted, and whether the body was still busy.
struct LiftOutcome {
  double pushed_s = 0.0;
  bool still_busy = false;
};

LiftOutcome lift_against_a_still_robot(double raise) {
  BodyRig r(11);
  const core::ChannelModes modes = core::all_channels(core::ChannelMode::coupled);
  // The hand at a carrying height, 0.23 m below the push (the patience runs once the hand is
  // up there, so from a hand on the floor the push would last as long as that reach too).
  for (auto& arm : r.robot.arms) arm.X_B_EE = {{0.5, -0.2, 0.8}, {1.0, 0.0, 0.0, 0.0}};
  core::SafetyReport safety;
  r.body.begin_tick(0.0, r.robot, &safety, modes, r.hand);
  r.body.raise_for(ParticipantBody::hand_high(r.robot.torso) + raise);
  LiftOutcome out;
  for (int k = 1; k < 6000; ++k) {
    const double t = 0.01 * k;
    (void)r.write(t);
    r.body.begin_tick(t, r.robot, &safety, modes, r.hand);
    if (r.body.motion() == "lift_push") out.pushed_s += 0.01;
  }
  out.still_busy = r.body.busy();
  return out;
}

TEST(ParticipantBody, AShortCoupledTorsoRaiseIsPushedUntilTheTorsoIsSeenToRise) {
  // 4 cm is less than the torso coasts after the hand is let go (the reaction and the hand's
  // return at v_T): before, that push was let go in the tick it began, the hand never left
  // the region and the torso never rose (the held bottle then met the shelf board's edge).
  // The robot here does not rise at all, so the person keeps pushing for their patience.
  const LiftOutcome short_raise = lift_against_a_still_robot(0.04);
  EXPECT_GE(short_raise.pushed_s, 2.5);
  EXPECT_FALSE(short_raise.still_busy);  // and then lets go: not forever
  // A long raise that never comes is let go after the same patience.
  const LiftOutcome long_raise = lift_against_a_still_robot(0.15);
  EXPECT_GE(long_raise.pushed_s, 2.5);
  EXPECT_LE(long_raise.pushed_s, 5.0);
  EXPECT_FALSE(long_raise.still_busy);
}

// A coupled raise of `raise` m on a robot that does what the project's controller asks: the
// torso at the controller's target (rising at v_T while the hand's target is above the
// region's top, eq. 6), the hand at its target, both starting where given. With `pulled_in`,
// the person first grips and pulls the hand in by that much (their own hand is then away
// from where it rests). 36 s at 100 Hz; where the torso ends.
double raise_with_the_controller(std::uint64_t seed, double raise, double torso = 0.15,
                                 double hand_z = 0.8, double pulled_in = 0.0) {
  BodyRig r(seed);
  r.robot.torso = torso;
  const core::ChannelModes modes = core::all_channels(core::ChannelMode::coupled);
  core::Controller controller{kController};
  controller.set_modes(modes);
  for (auto& arm : r.robot.arms) arm.X_B_EE = {{0.5, -0.2, hand_z}, {1.0, 0.0, 0.0, 0.0}};
  core::SafetyReport safety;
  const auto tick = [&](double t) {
    core::OperatorInput input = r.write(t);
    // The gaze raised 0.3 rad, inside both eq. 2 thresholds: only the hand moves the torso.
    input.headset.R_O_H = {std::cos(0.15), 0.0, -std::sin(0.15), 0.0};
    const core::StepResult step = controller.step(input, r.robot, core::Perception{}, t);
    follow_commands(step, r.robot);
    r.body.begin_tick(t, r.robot, &safety, modes, r.hand);
  };
  r.body.begin_tick(0.0, r.robot, &safety, modes, r.hand);
  int k = 1;
  if (pulled_in > 0.0) {
    r.hand.press_grip(0.5);  // after the controller's first tick, which sees no edge
    for (; k < 150; ++k) tick(0.01 * k);
    core::Pose in = r.robot.arms[core::index(core::Side::right)].X_B_EE;
    in.p.x -= pulled_in;
    r.hand.reach(in, 0.01 * k, r.robot);
    for (; k < 600; ++k) tick(0.01 * k);
  }
  r.body.raise_for(ParticipantBody::hand_high(r.robot.torso) + raise);
  for (const int end = k + 3000; k < end; ++k) tick(0.01 * k);
  return r.robot.torso;
}

// The hand is let go early, so that the torso, which rises until the hand is back below the
// region's top, stops near its goal. That coast was taken as the reaction plus the whole
// return of the hand (0.6 s); but from just above the top the hand is back below it early in
// the return, and the torso stopped 2-4 cm short for most profiles (traced: seed 2,
// participant 2, a bottle then carried at the height the short torso allowed met the high
// table's edge: drop:bottle_3 during go_to_target). Fails with the old coast (profile 11:
// 3.6 cm short of a 7 cm raise, profile 8 2.6 cm).
TEST(ParticipantBody, ACoupledTorsoRaiseIsLetGoToStopNearItsGoal) {
  for (const std::uint64_t seed : {2, 3, 5, 7, 8, 11}) {
    for (const double raise : {0.07, 0.12}) {
      const double goal = 0.15 + raise;
      const double torso = raise_with_the_controller(seed, raise);
      // Not short of the goal by more than 2 cm. Past it by up to 6 cm for a slow hand
      // (profile 2: its return takes longer than 0.6 s), a torso higher than needed.
      EXPECT_GE(torso, goal - 0.02) << "profile " << seed << ", raise " << raise;
      EXPECT_LE(torso, goal + 0.07) << "profile " << seed << ", raise " << raise;
    }
  }
}

// From a hand low down (a bottle just pulled out from the shelf's lower board, torso at its
// bottom) the push to the region's top is longer than anyone's comfortable travel: the person
// re-clutches on the way, and the primary sub-movement of the reach falls short of its end.
// Before, the 3 s patience ran from the push's start and ended it before the hand was above
// the top: the torso never rose (traced: seed 1, participant 7, bottle_3 then carried low met
// the high table's edge). The patience now runs once the hand is where the person sent it.
// Fails without that (profile 8 keeps the torso at 0.07 m; the others get over the top just
// in time here, on a robot that follows at once).
TEST(ParticipantBody, ACoupledTorsoRaiseFromAHandLowDownStillRaisesTheTorso) {
  // The last profile is the traced participant's.
  for (const std::uint64_t seed : {2ULL, 3ULL, 5ULL, 7ULL, 8ULL, 11ULL, 8581286081765471666ULL}) {
    const double torso = raise_with_the_controller(seed, 0.07, 0.07, 0.54, 0.2);
    EXPECT_GE(torso, 0.07 + 0.07 - 0.02) << "profile " << seed;
  }
}

// A participant (profile `seed`, every channel in `mode`) asked to lower the torso by 0.10 m
// while it stays where it is, as when the safety layer holds it above something under an arm
// (the display shows it blocked). A minute at 100 Hz: how long the gaze was tilted down, how
// many times the right touchpad was pressed, and whether the body was still busy.
struct HeldTorsoOutcome {
  double tilted_s = 0.0;
  int presses = 0;
  bool still_busy = false;
};

HeldTorsoOutcome lower_a_held_torso(std::uint64_t seed, core::ChannelMode mode) {
  BodyRig r(seed);
  r.robot.torso = 0.25;
  const core::ChannelModes modes = core::all_channels(mode);
  core::SafetyReport safety;
  safety.torso.down_blocked = true;
  r.body.begin_tick(0.0, r.robot, &safety, modes, r.hand);
  r.body.raise_for(ParticipantBody::hand_low(r.robot.torso) - 0.10);
  HeldTorsoOutcome out;
  bool was_pressed = false;
  for (int k = 1; k < 6000; ++k) {
    const double t = 0.01 * k;
    const core::OperatorInput input = r.write(t);
    const bool pressed = input.hands[core::index(core::Side::right)].touchpad.pressed;
    if (pressed && !was_pressed) ++out.presses;
    was_pressed = pressed;
    r.body.begin_tick(t, r.robot, &safety, modes, r.hand);
    if (r.body.motion() == "gaze_tilt") out.tilted_s += 0.01;
  }
  out.still_busy = r.body.busy();
  return out;
}

// Coupled, the torso is lowered by looking down (eq. 2). Before, the person looked down for
// the rest of the trial (traced: 535 s of it, then time_out:bottle_2 go_to_object); now they
// look up again after their patience.
TEST(ParticipantBody, ALookDownTheTorsoDoesNotFollowEndsAfterThePatience) {
  const HeldTorsoOutcome out = lower_a_held_torso(11, core::ChannelMode::coupled);
  EXPECT_GE(out.tilted_s, 2.5);  // looked down for a while
  EXPECT_LE(out.tilted_s, 5.0);  // but not for the whole minute
  EXPECT_FALSE(out.still_busy);
}

// Baseline, by torso-down presses. Before, they came every second or two for as long as the
// trial lasted (traced: about 300 presses, then a time-out).
TEST(ParticipantBody, TorsoPressesTheTorsoDoesNotFollowEndAfterAFew) {
  const HeldTorsoOutcome out = lower_a_held_torso(5, core::ChannelMode::baseline);
  EXPECT_GE(out.presses, 2);  // tried more than once
  EXPECT_LE(out.presses, 3);  // then stopped
  EXPECT_FALSE(out.still_busy);
}

}  // namespace
}  // namespace bodyfollow::eval
