#include "bodyfollow/eval/participant_body.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "bodyfollow/core/eigen_conversions.hpp"
#include "bodyfollow/eval/human_min_jerk.hpp"
#include "bodyfollow/eval/human_reaction.hpp"

namespace bodyfollow::eval {
namespace {

constexpr double kYawTolerance = 0.12;    // rad: facing well enough to reach
constexpr double kDriveTolerance = 0.08;  // m: standing close enough (the hand takes up the rest)
constexpr double kGazeMargin = 0.08;      // rad kept inside a coupling threshold, or past it
constexpr double kPushBeyond = 0.03;      // m the hand is held past the region's boundary
constexpr double kMaxHold = 4.0;          // s: a long press is re-judged after this long
// A drive the safety layer refuses (the robot stays put, the wrist shows red) is noticed after
// a reaction time and this long a look; the hand then comes in toward this x (B: about over
// the base's front half, clear of furniture the base may stand at), and a forward push
// goes this much higher each time. After this many refusals the body stays where it is.
constexpr double kNoticeRefusal = 0.5;
constexpr double kClearOfFurniture = 0.25;
constexpr double kPullIn = 0.15;  // m: at most this far in at a time (a held object swings)
// m higher a push goes after an elbow alert ended the last one, and per refused forward push.
constexpr double kRaiseAfterBlock = 0.07;
// Per body move: refused drives, refused turns, blocked pushes; and torso presses in a row
// that the torso does not follow.
constexpr int kMaxRefusals = 3;
// A body move whose base has travelled kFruitlessTravel without coming kHeadway nearer its
// stand is given up, and the person works from where the robot stands: drives and pushes that
// the safety layer slows and deflects near furniture could otherwise undo each other for
// minutes (in the seed-1 Phase II run alone, participant 3 pushed the base back and forth by
// 0.1 m beside the wall organizer for 90 s with the bottle in hand; with the rule they stood
// there and placed it). A robot that is only slow, or held, travels little and is not given
// up on this way; nor is a detour or a turn on the spot.
constexpr double kHeadway = 0.02;          // m
constexpr double kFruitlessTravel = 0.30;  // m

constexpr double kRefusedShare = 0.1;  // of the asked velocity: below it the base is held
constexpr double kHalfLength = 0.3585, kHalfWidth = 0.2485;  // safety.base footprint
// m from the base centre to any furniture for a turn at a useful speed: the corners (0.44 m)
// plus most of the safety layer's slow-down distance, within which it damps the base
// (safety.base.slow_distance 0.5 m).
constexpr double kTurnRadius = 0.75;
// m more room than here that makes a spot worth stepping to when nowhere near is open enough.
constexpr double kRoomierBy = 0.1;
// The grasp frame's comfortable heights (B) with the torso at kTorsoReference; they rise and
// fall with the torso. The band the study's trials reach without straining the arm: 0.55 m
// (organizing's lower board) to 0.90 m (above it the arm nears its limits at 0.45 m ahead).
constexpr double kTorsoReference = 0.15;
constexpr double kHandLow = 0.55, kHandHigh = 0.90;
constexpr double kReturnTime = 0.6;  // s: the hand's return from a lift push to its rest
// m: the torso is seen to rise (a lift push is let go early only once it has), and s after
// which a push under which it has not risen that much is let go anyway (the torso at a limit
// or held).
constexpr double kSeenToRise = 0.005;
constexpr double kLiftPatience = 3.0;
constexpr double kFaceTheWay = 0.4;  // m: a goal this far (mostly behind) is driven to facing it
// The camera looks this far below the headset's gaze (head.pitch_offset): a person looks at
// the object on the display, so the headset points that much above it.
constexpr double kPitchOffset = 0.52;

double wrap(double a) {
  return std::remainder(a, 2.0 * std::numbers::pi);
}

bool coupled(core::ChannelMode mode) {
  return mode != core::ChannelMode::baseline;
}

}  // namespace

ParticipantBody::ParticipantBody(const ParticipantProfile& profile,
                                 const core::ControllerConfig& controller, HumanRandom& rng)
    : profile_(profile), gaze_profile_(profile), controller_(controller), rng_(rng) {
  // A deliberate turn looks past the eq. 3 threshold even if that is beyond comfort.
  const double pan_threshold =
      controller.perception_coupling.activation_ratio * controller.head.pan_max;
  gaze_profile_.neck_yaw_comfort_rad =
      std::max(profile.neck_yaw_comfort_rad, pan_threshold + kGazeMargin + 0.01);
}

std::optional<std::array<double, 3>> ParticipantBody::open_spot(
    const core::BaseOdometry& base, const std::array<double, 3>& goal) const {
  // The nearest point (in 8 directions, 0.25 m apart) where the base can turn, the one nearer
  // the goal among equally near ones. A person sees where the room is open. Where no point
  // nearby is open enough (a cramped room), the roomiest one, if it is clearly roomier than
  // here: the turn there is slower (the safety layer damps it) but not refused.
  std::optional<std::array<double, 3>> best;
  double best_cost = std::numeric_limits<double>::infinity();
  std::optional<std::array<double, 3>> roomiest;
  double most_room = clearance(base.x, base.y) + kRoomierBy;
  for (const double distance : {0.25, 0.5, 0.75}) {
    for (int k = 0; k < 8; ++k) {
      const double a = base.yaw + k * std::numbers::pi / 4.0;
      const std::array<double, 3> p{base.x + distance * std::cos(a),
                                    base.y + distance * std::sin(a), base.yaw};
      if (!base_fits(furniture_, p, kHalfLength, kHalfWidth, 0.10)) continue;
      // Carrying under coupled control, backing up means pulling the loaded hand in past the
      // region's back edge, against the robot's own arm: any other way out is better.
      const bool awkward = carrying_ && coupled(modes_.base_forward_backward) &&
                           std::cos(k * std::numbers::pi / 4.0) < -0.3;
      const double room = clearance(p[0], p[1]);
      if (room < kTurnRadius) {
        const double worth = room - (awkward ? kRoomierBy : 0.0);
        if (worth > most_room) {
          most_room = worth;
          roomiest = p;
        }
        continue;
      }
      const double cost =
          distance + 0.1 * std::hypot(goal[0] - p[0], goal[1] - p[1]) + (awkward ? 1.0 : 0.0);
      if (cost < best_cost) {
        best_cost = cost;
        best = p;
      }
    }
    if (best) return best;
  }
  return roomiest;
}

double ParticipantBody::clearance(double x, double y) const {
  double room = std::numeric_limits<double>::infinity();
  for (const Footprint& f : furniture_) room = std::min(room, distance_to(f, x, y));
  return room;
}

bool ParticipantBody::rotation_free(double x, double y) const {
  return clearance(x, y) >= kTurnRadius;
}

std::array<double, 3> ParticipantBody::best_stand(const Footprint& area, const core::Vec3& p,
                                                  double reach, double lateral) const {
  std::array<double, 3> best{};
  double best_cost = std::numeric_limits<double>::infinity();
  for (int edge = 0; edge < 4; ++edge) {
    for (double extra = 0.0; extra <= 0.2001; extra += 0.05) {
      for (const double side : {lateral, 0.5 * lateral}) {
        const std::array<double, 3> pose = stand_pose(area, p, edge, reach + extra, side);
        if (!base_fits(furniture_, pose, kHalfLength, kHalfWidth, 0.10)) continue;
        const double cost = std::hypot(pose[0] - robot_.odometry.x, pose[1] - robot_.odometry.y) +
                            0.3 * std::abs(wrap(pose[2] - robot_.odometry.yaw)) + 2.0 * extra +
                            (side == lateral ? 0.0 : 0.3);
        if (cost < best_cost) {
          best_cost = cost;
          best = pose;
        }
      }
    }
  }
  if (best_cost == std::numeric_limits<double>::infinity()) {
    // Nowhere free: the nearest edge (the safety layer keeps the base off the furniture).
    return stand_pose(area, p, 0, reach, lateral);
  }
  return best;
}

std::pair<std::array<double, 3>, int> ParticipantBody::best_place_stand(const ObjectTask& task,
                                                                        double reach,
                                                                        double lateral) const {
  std::pair<std::array<double, 3>, int> best{{}, 0};
  double best_cost = std::numeric_limits<double>::infinity();
  // Measured from the line ahead of the hand (lateral of the base centre): the place point
  // nearest it needs the least base motion sideways.
  const double c = std::cos(robot_.odometry.yaw), s = std::sin(robot_.odometry.yaw);
  const std::array<double, 2> from{robot_.odometry.x - lateral * s,
                                   robot_.odometry.y + lateral * c};
  for (int edge = 0; edge < 4; ++edge) {
    const core::Vec3 p = place_point(task, edge, from);
    for (double extra = 0.0; extra <= 0.2001; extra += 0.05) {
      for (const double side : {lateral, 0.5 * lateral}) {
        const std::array<double, 3> pose =
            stand_pose(task.place_area, p, edge, reach + extra, side);
        if (!base_fits(furniture_, pose, kHalfLength, kHalfWidth, 0.10)) continue;
        const double cost = std::hypot(pose[0] - robot_.odometry.x, pose[1] - robot_.odometry.y) +
                            0.3 * std::abs(wrap(pose[2] - robot_.odometry.yaw)) + 2.0 * extra +
                            (side == lateral ? 0.0 : 0.3);
        if (cost < best_cost) {
          best_cost = cost;
          best = {pose, edge};
        }
      }
    }
  }
  if (best_cost == std::numeric_limits<double>::infinity()) {
    return {stand_pose(task.place_area, place_point(task, 0, from), 0, reach, lateral), 0};
  }
  return best;
}

void ParticipantBody::start(const std::array<double, 3>& pose, double t) {
  goal_ = pose;
  reset_headway();
  blocked_pushes_ = 0;
  refused_drives_ = 0;
  refused_turns_ = 0;
  refused_since_ = -1.0;
  refused_rest_x_ = std::numeric_limits<double>::infinity();
  detour_.reset();
  drive_first_ = false;
  turn_here_ = false;
  heading_.reset();
  motion_ = Motion::none;
  ready_at_ = t;
}

void ParticipantBody::nudge_toward(const core::Vec3& goal_B, const core::RobotState& robot,
                                   double t) {
  const auto beyond = [](double v, double lo, double hi) {
    return v > hi ? v - hi : (v < lo ? v - lo : 0.0);
  };
  const double ex = beyond(goal_B.x, 0.25, 0.55);
  const double ey = beyond(goal_B.y, -0.35, 0.35);
  const double ez = beyond(goal_B.z, hand_low(robot.torso), hand_high(robot.torso));
  if (std::abs(ez) > 0.02) set_torso_goal(robot.torso + ez);
  // Step the base by what lies beyond a comfortable reach (at least a drive's worth toward
  // it: a smaller goal counts as reached before the base moves).
  double dx = ex, dy = ey;
  if (std::abs(dx) < 0.03 && std::abs(dy) < 0.03) {
    dx = (goal_B.x > 0.4 ? 1.0 : -1.0) * 1.25 * kDriveTolerance;
  }
  const double c = std::cos(robot.odometry.yaw), s = std::sin(robot.odometry.yaw);
  goal_ = std::array<double, 3>{robot.odometry.x + dx * c - dy * s,
                                robot.odometry.y + dx * s + dy * c, robot.odometry.yaw};
  reset_headway();
  detour_.reset();
  heading_.reset();
  turn_here_ = false;
  motion_ = Motion::none;
  ready_at_ = t;
}

void ParticipantBody::set_torso_goal(double torso) {
  const double goal =
      std::clamp(torso, controller_.torso.min_position, controller_.torso.max_position);
  if (std::abs(goal - robot_.torso) > 0.6 * controller_.torso.step) torso_goal_ = goal;
  still_presses_ = 0;
}

void ParticipantBody::end_torso_motion(double t) {
  motion_ = Motion::none;
  torso_goal_ = -1.0;
  still_presses_ = 0;
  ready_at_ = t + 0.5;
}

double ParticipantBody::hand_low(double torso) {
  return kHandLow + (torso - kTorsoReference);
}
double ParticipantBody::hand_high(double torso) {
  return kHandHigh + (torso - kTorsoReference);
}

double ParticipantBody::lift_coast_s(const core::RobotState& robot,
                                     const ParticipantHand& hand) const {
  // The hand comes back (min-jerk over kReturnTime) after the reaction; the torso stops once
  // the hand is back below the region's top, which is early in the return when the hand is
  // just above it. (Taking the whole return, the torso stopped 2-4 cm short for most
  // profiles: traced, a bottle then carried low met the high table's edge.)
  const double z = robot.arms[core::index(hand.side())].X_B_EE.p.z;
  const double above = z - controller_.manipulation_coupling.z_max;
  const double back = z - rest_B_.p.z;
  const double share = back > 1e-3 ? std::clamp(above / back, 0.0, 1.0) : 0.0;
  return profile_.simple_reaction_s + kReturnTime * min_jerk_tau(share);
}

void ParticipantBody::raise_for(double z_B) {
  if (z_B > hand_high(robot_.torso)) set_torso_goal(robot_.torso + (z_B - hand_high(robot_.torso)));
  if (z_B < hand_low(robot_.torso)) set_torso_goal(robot_.torso - (hand_low(robot_.torso) - z_B));
}

void ParticipantBody::begin_tick(double t, const core::RobotState& robot,
                                 const core::SafetyReport* safety, const core::ChannelModes& modes,
                                 ParticipantHand& hand) {
  robot_ = robot;
  modes_ = modes;
  if (safety != nullptr) see_safety(t, *safety, hand);
  if (!busy() && torso_goal_ < 0.0) return;
  if (goal_ && !making_headway(robot.odometry)) {
    // Moving without getting nearer: stand here; the task plan reaches from here or moves
    // the body again. A pushing hand comes back in. Facing the way, the person still turns
    // to face what the stand faces: the rest of the way is the hand's, reaching ahead
    // (traced: seed 1, participants 6 and 10 stood 0.1-0.2 m short of the wall organizer's
    // stand, turned 1 rad from it, and dropped bottle_2 reaching for the organizer sideways).
    const std::optional<double> stand_yaw =
        heading_ && !detour_ ? std::optional<double>((*goal_)[2]) : std::nullopt;
    stand_here();
    if (motion_ == Motion::push) end_push(t, robot, hand, rest_B_);
    if (stand_yaw && std::abs(wrap(*stand_yaw - robot.odometry.yaw)) > kYawTolerance) {
      goal_ = std::array<double, 3>{robot.odometry.x, robot.odometry.y, *stand_yaw};
      turn_here_ = true;
      reset_headway();
    }
    if (!busy()) return;
  }
  const std::array<double, 3> goal =
      detour_ ? *detour_
              : goal_.value_or(
                    std::array<double, 3>{robot.odometry.x, robot.odometry.y, robot.odometry.yaw});
  const double c = std::cos(robot.odometry.yaw), s = std::sin(robot.odometry.yaw);
  const double wx = goal[0] - robot.odometry.x, wy = goal[1] - robot.odometry.y;
  const double e[2] = {c * wx + s * wy, -s * wx + c * wy};
  const double e_yaw = wrap((heading_ && !detour_ ? *heading_ : goal[2]) - robot.odometry.yaw);
  const double v =
      slow_ ? controller_.base.translation_speed_slow : controller_.base.translation_speed_fast;
  const double w =
      slow_ ? controller_.base.rotation_speed_slow : controller_.base.rotation_speed_fast;
  const double reaction = profile_.simple_reaction_s;
  // End the motion in progress when its goal is (about to be) met: the person stops with
  // their reaction time of anticipation.
  switch (motion_) {
    case Motion::pad_turn:
      if (drive_refused(t)) {
        right_pad_ = {};  // the thumb comes off the pad
        step_into_room(t, robot, goal);
        return;
      }
      if (right_pad_.done(t)) {
        motion_ = Motion::none;
        ready_at_ = t + sample_simple_reaction_s(profile_, rng_);
      }
      return;
    case Motion::pad_torso:
      if (right_pad_.done(t)) {
        motion_ = Motion::none;
        // The torso needs a moment to get there before the next judgement.
        ready_at_ = t + 0.5 + sample_simple_reaction_s(profile_, rng_);
      }
      return;
    case Motion::pad_drive:
      if (drive_refused(t)) {
        left_pad_ = {};  // the thumb comes off the pad
        clear_hand_of_furniture(t, robot, hand);
        return;
      }
      if (left_pad_.done(t)) {
        motion_ = Motion::none;
        ready_at_ = t + sample_simple_reaction_s(profile_, rng_);
      }
      return;
    case Motion::gaze_tilt: {
      const double d = torso_goal_ - robot.torso;
      if (std::abs(d) < 0.01 + controller_.torso.speed * reaction || d * tilt_sign_ < 0.0) {
        end_torso_motion(t);
        return;
      }
      tilt_progress_.observe(robot.torso, t, kSeenToRise);
      if (tilt_progress_.still_for(t) <= kLiftPatience) return;
      // Looking down and the torso does not sink: the display shows why. A held hand above the
      // region's top raises it as fast (eq. 4 against eq. 2): the person brings that hand down
      // inside the region and looks down again. Otherwise (the safety layer holds the torso
      // above something under an arm) they look up again and work from this height. Traced:
      // seed 3, participant 1 looked down at bottle_2's table for the last 535 s of the trial,
      // the torso held at 0.23 m (time_out:bottle_2 go_to_object).
      const core::Pose& ee = robot.arms[core::index(hand.side())].X_B_EE;
      const double top = controller_.manipulation_coupling.z_max;
      if (hand.active() && ee.p.z > top) {
        core::Pose lowered = ee;
        lowered.p.z = top - kPushBeyond;
        hand.reach(lowered, t + sample_simple_reaction_s(profile_, rng_), robot);
        motion_ = Motion::none;
        ready_at_ = t + 0.5;
      } else {
        end_torso_motion(t);
      }
      return;
    }
    case Motion::lift_push: {
      const double d = torso_goal_ - robot.torso;
      // Let go early enough that the torso stops near its goal: it keeps rising until the
      // hand is back below the region's top (lift_coast_s).
      // But only once it is seen to rise: for a raise shorter than that coast the person
      // still pushes, briefly (before, raises of 3-7 cm were let go before the hand had
      // left the region, and the torso never moved).
      lift_progress_.observe(robot.torso, t, kSeenToRise);
      // The person judges the torso once their own hand is up there. Traced: seed 1,
      // participant 7 pushed from 0.54 m, re-clutched on the way (the push is longer than
      // their comfortable travel), and their hand's primary sub-movement stopped 7 cm short
      // of the region's top when the 3 s were over: the torso never rose, and bottle_3, carried
      // with the torso at its lowest, met the high table's edge.
      if (!hand.settled(t)) lift_progress_.not_judged_before(t);
      const bool risen = lift_progress_.moved();
      const bool stuck = lift_progress_.still_for(t) > kLiftPatience;
      if ((risen && d < 0.01 + controller_.torso.speed * lift_coast_s(robot, hand)) || stuck) {
        hand.reach(rest_B_, t + sample_simple_reaction_s(profile_, rng_), robot);
        end_torso_motion(t);
      }
      return;
    }
    case Motion::gaze_turn:
      if (drive_refused(t)) {
        step_into_room(t, robot, goal);  // the gaze comes back inside the threshold
        return;
      }
      if (std::abs(e_yaw) < kYawTolerance * 0.5 + w * reaction || e_yaw * turn_sign_ < 0.0) {
        motion_ = Motion::none;
        ready_at_ = t + 0.5;
      }
      return;
    case Motion::push:
      if (elbow_alert_) {
        // The elbow came close to something (red on the display, the arm is held): bring the
        // hand back in and push again higher up, clear of what the elbow met; after as many
        // tries as a refused drive gets, stand here (the task plan takes over).
        ++blocked_pushes_;
        end_push(t, robot, hand, rest_B_);
        if (blocked_pushes_ > kMaxRefusals) stand_here();
        return;
      }
      if (drive_refused(t)) {
        clear_hand_of_furniture(t, robot, hand);
        return;
      }
      if (std::abs(e[push_axis_]) < kDriveTolerance * 0.5 + v * reaction ||
          e[push_axis_] * push_sign_ < 0.0) {
        end_push(t, robot, hand, rest_B_);
      }
      return;
    case Motion::none:
      break;
  }
  if (t < ready_at_ || !hand.settled(t)) return;

  // The torso first (the height the hand needs): baseline one touchpad click at a time.
  // Coupled, down by looking below the eq. 2 threshold (just under level with the 30 degree
  // pitch offset); up by holding the hand above the region's top (eq. 6), since looking
  // past the upper threshold would take a neck extension of about 55 degrees.
  if (torso_goal_ >= 0.0) {
    const double d = torso_goal_ - robot.torso;
    if (coupled(modes.torso) && std::abs(d) > 0.01 + controller_.torso.speed * reaction) {
      if (d < 0.0) {
        tilt_sign_ = -1.0;
        tilt_progress_.begin(robot.torso, t, tilt_sign_);
        motion_ = Motion::gaze_tilt;
        return;
      }
      if (!hand.active()) {
        if (!hand.pressing(t)) hand.press_grip(t);
        return;
      }
      rest_B_ = robot.arms[core::index(hand.side())].X_B_EE;
      lift_progress_.begin(robot.torso, t, +1.0);
      core::Pose push = rest_B_;
      push.p.z = controller_.manipulation_coupling.z_max + kPushBeyond;
      hand.reach(push, t, robot);
      motion_ = Motion::lift_push;
      return;
    }
    if (!coupled(modes.torso) && std::abs(d) > 0.6 * controller_.torso.step) {
      // Presses the torso does not follow (the safety layer holds it; the display shows it
      // blocked) end after as many as a refused drive gets, and the person works from this
      // height. Traced under the no-slip physics tried (docs/study-experiments.md): seed 3,
      // participant 4 pressed torso-down about 300 times at bottle_2's table until the trial timed
      // out.
      if (still_presses_ == 0 || std::abs(robot.torso - press_from_) >= kSeenToRise) {
        press_from_ = robot.torso;
        still_presses_ = 0;
      }
      if (still_presses_ >= kMaxRefusals) {
        end_torso_motion(t);
        return;
      }
      ++still_presses_;
      right_pad_ = plan_pad_press(profile_, d > 0.0 ? kPadUp : kPadDown, kRightPadAlternatives, 0.0,
                                  t, rng_);
      motion_ = Motion::pad_torso;
      return;
    }
    torso_goal_ = -1.0;
    if (!goal_) return;
  }
  if (!goal_) return;

  const double distance = std::hypot(e[0], e[1]);
  if (heading_ && distance <= kDriveTolerance) {
    // There: now the standing pose's own heading, turned to on the spot (stepping into the
    // open to turn would start the way there again).
    heading_.reset();
    turn_here_ = true;
    return;
  }
  // Far and mostly behind: face the way first, as a person walks forward across a room; and
  // backing the base in coupled control pulls the hand past the region's back edge, swinging
  // what it holds against the robot's body.
  const bool backing_loaded =
      carrying_ && coupled(modes.base_forward_backward) && distance > kDriveTolerance;
  // Sideways toward the other arm's side: the loaded hand would be held past the region's far
  // edge, across the body, where the arm cannot hold what it carries level. Face that way and
  // drive forward instead, as one turns to walk where the free hand points.
  const double hand_side = hand.side() == core::Side::left ? 1.0 : -1.0;
  const bool crossing_loaded = carrying_ && coupled(modes.base_sideways) &&
                               distance > kDriveTolerance && std::abs(e[1]) > std::abs(e[0]) &&
                               e[1] * hand_side < 0.0;
  // Only with room to turn here and at the stand: where the turn back to the stand's heading
  // is held, the robot ends up reaching sideways from beside its stand (traced: the wall
  // organizer's stand, beside the low table).
  if (!detour_ && !heading_ && !turn_here_ &&
      (((distance > kFaceTheWay || backing_loaded) && e[0] < -0.5 * distance) || crossing_loaded) &&
      rotation_free(robot.odometry.x, robot.odometry.y) && rotation_free(goal[0], goal[1])) {
    heading_ = std::atan2(wy, wx);
    return;
  }
  bool turn = !detour_ && std::abs(e_yaw) > kYawTolerance;
  const bool cramped = turn && !rotation_free(robot.odometry.x, robot.odometry.y);
  // Drive to the stand first and turn there: when it is open and here is not, or when the
  // turn was refused here with nowhere roomier near (step_into_room).
  if (turn && distance > kDriveTolerance &&
      (drive_first_ || (cramped && rotation_free(goal[0], goal[1])))) {
    turn = false;
  } else if (const auto open =
                 cramped && !turn_here_ ? open_spot(robot.odometry, goal) : std::nullopt) {
    detour_ = open;  // step into the open to turn there
    return;
  }
  // Otherwise, cramped with nowhere open nearby, turn here (the safety layer watches the base).
  if (turn) {
    turn_sign_ = e_yaw > 0.0 ? 1.0 : -1.0;
    if (coupled(modes.base_rotation)) {
      motion_ = Motion::gaze_turn;
    } else {
      const double hold = std::clamp(std::abs(e_yaw) / w - reaction, 0.0, kMaxHold);
      right_pad_ = plan_pad_press(profile_, turn_sign_ > 0.0 ? kPadLeft : kPadRight,
                                  kRightPadAlternatives, hold, t, rng_);
      motion_ = Motion::pad_turn;
    }
    return;
  }
  if (distance <= kDriveTolerance) {
    if (detour_) {
      // In the open: the approach to the stand starts from here. Its headway is measured
      // afresh: measured against the gap before the detour, a stand the detour led away from
      // was given up 0.3 m into the approach, short of it (traced: seed 3, participant 4 stood
      // 0.19 m short of bottle_2's stand and knocked it over reaching 0.9 m for it).
      detour_.reset();
      reset_headway();
    } else if (std::abs(e_yaw) <= kYawTolerance) {
      goal_.reset();
    }
    return;
  }
  push_axis_ = std::abs(e[0]) >= std::abs(e[1]) ? 0 : 1;
  push_sign_ = e[push_axis_] > 0.0 ? 1.0 : -1.0;
  const core::ChannelMode mode =
      push_axis_ == 0 ? modes.base_forward_backward : modes.base_sideways;
  if (coupled(mode)) {
    if (!hand.active()) {
      if (!hand.pressing(t)) hand.press_grip(t);
      return;
    }
    // Hold the hand past the region's boundary on that axis; come back to where it was.
    const core::ManipulationCouplingConfig& r = controller_.manipulation_coupling;
    const core::Pose& ee = robot.arms[core::index(hand.side())].X_B_EE;
    rest_B_ = ee;
    rest_B_.p.x = std::clamp(ee.p.x, r.x_min + 0.05, r.x_max - 0.05);
    rest_B_.p.y = std::clamp(ee.p.y, r.y_min + 0.05, r.y_max - 0.05);
    // Near shoulder height, where the arm reaches farthest (a push the arm cannot follow
    // would leave the IK's best effort wandering).
    // After a refused forward push the hand also goes higher, over what it was beside.
    const int raises =
        (blocked_pushes_ > 0 ? 1 : 0) + (push_axis_ == 0 && push_sign_ > 0.0 ? refused_drives_ : 0);
    const double raise = kRaiseAfterBlock * raises;
    const double top = hand_high(robot.torso) + raise;
    // Not lower than a held object must stay (it would meet a rim on the way).
    rest_B_.p.z = std::max(std::clamp(ee.p.z, top - 0.15, top), std::min(ee.p.z, keep_above_));
    if (blocked_pushes_ > 0) rest_B_.p.x = std::max(rest_B_.p.x, 0.40);
    rest_B_.p.x = std::min(rest_B_.p.x, refused_rest_x_);
    core::Pose push = rest_B_;
    if (push_axis_ == 0) {
      push.p.x = push_sign_ > 0.0 ? r.x_max + kPushBeyond : r.x_min - kPushBeyond;
    } else {
      push.p.y = push_sign_ > 0.0 ? r.y_max + kPushBeyond : r.y_min - kPushBeyond;
    }
    hand.reach(push, t, robot);
    motion_ = Motion::push;
  } else {
    const double angle = push_axis_ == 0 ? (push_sign_ > 0.0 ? kPadUp : kPadDown)
                                         : (push_sign_ > 0.0 ? kPadLeft : kPadRight);
    const double hold = std::clamp(std::abs(e[push_axis_]) / v - reaction, 0.0, kMaxHold);
    left_pad_ = plan_pad_press(profile_, angle, kLeftPadAlternatives, hold, t, rng_);
    motion_ = Motion::pad_drive;
  }
}

void ParticipantBody::see_safety(double t, const core::SafetyReport& safety,
                                 const ParticipantHand& hand) {
  slow_ = safety.speed.mode == core::BaseSpeedMode::slow;
  // The elbow shown red (the arm is held), or the wrist red with the hand's motion toward a
  // box taken out (it does not follow the controller).
  const std::size_t arm = core::index(hand.side());
  elbow_alert_ = safety.alerts.elbow[arm] ||
                 (safety.alerts.wrist[arm] && safety.arms[arm].end_effector.removed > 0.02);
  // Refused: the direction is blocked (a hand beside furniture; the controller then asks for
  // nothing that way, so this is not seen in the velocities), or the base filter lets almost
  // none of the asked velocity through (an obstacle at the stop distance, or constraints it
  // cannot meet together): the robot does not move. A turn likewise: the base filter holds a
  // turn that would swing the base into what is near (it damps the turn with the clearance
  // and stops it at the stop distance).
  const core::MotionBlocks& b = safety.blocks;
  const bool driving = motion_ == Motion::push || motion_ == Motion::pad_drive;
  const bool turning = motion_ == Motion::gaze_turn || motion_ == Motion::pad_turn;
  const double sign = turning ? turn_sign_ : push_sign_;
  const bool blocked = turning           ? (sign > 0.0 ? b.turn_left : b.turn_right)
                       : push_axis_ == 0 ? (sign > 0.0 ? b.forward : b.backward)
                                         : (sign > 0.0 ? b.left : b.right);
  const double asked = turning           ? safety.base.requested.wz
                       : push_axis_ == 0 ? safety.base.requested.vx
                                         : safety.base.requested.vy;
  const double let = turning           ? safety.base.commanded.wz
                     : push_axis_ == 0 ? safety.base.commanded.vx
                                       : safety.base.commanded.vy;
  const bool held = asked * sign > 0.0 && let * sign < kRefusedShare * asked * sign;
  // And a drive let through that the base does not follow (the display shows it standing).
  stall_.watch(driving, robot_.odometry.x, robot_.odometry.y, t,
               std::hypot(safety.base.commanded.vx, safety.base.commanded.vy));
  const bool refused = (driving || turning) && (blocked || held || stall_.stalled());
  if (!refused) {
    refused_since_ = -1.0;
  } else if (refused_since_ < 0.0) {
    refused_since_ = t;
  }
}

bool ParticipantBody::drive_refused(double t) const {
  return refused_since_ >= 0.0 && t - refused_since_ > profile_.simple_reaction_s + kNoticeRefusal;
}

void ParticipantBody::end_push(double t, const core::RobotState& robot, ParticipantHand& hand,
                               const core::Pose& back_to) {
  hand.reach(back_to, t + sample_simple_reaction_s(profile_, rng_), robot);
  motion_ = Motion::none;
  ready_at_ = t + 0.5;
}

void ParticipantBody::count_refusal(double t, int& refusals) {
  ++refusals;
  refused_since_ = -1.0;
  motion_ = Motion::none;
  ready_at_ = t + 0.5;
}

void ParticipantBody::clear_hand_of_furniture(double t, const core::RobotState& robot,
                                              ParticipantHand& hand) {
  const bool pushing = motion_ == Motion::push;
  count_refusal(t, refused_drives_);
  if (refused_drives_ > kMaxRefusals) {
    // The robot will not go nearer with the hand where it can be: stand here; the task plan
    // reaches from here or moves the body again. A pushing hand comes back to where it was.
    stand_here();
    if (pushing) end_push(t, robot, hand, rest_B_);
    return;
  }
  if (!hand.active()) return;
  // The hand in toward the body, away from what it is beside.
  core::Pose in = robot.arms[core::index(hand.side())].X_B_EE;
  in.p.x = std::max(std::min(in.p.x, kClearOfFurniture), in.p.x - kPullIn);
  refused_rest_x_ = in.p.x;
  rest_B_ = in;
  end_push(t, robot, hand, in);
}

void ParticipantBody::step_into_room(double t, const core::RobotState& robot,
                                     const std::array<double, 3>& goal) {
  count_refusal(t, refused_turns_);
  const auto room = refused_turns_ > kMaxRefusals ? std::nullopt : open_spot(robot.odometry, goal);
  if (room) {
    detour_ = room;
    return;
  }
  // Nowhere roomier: the omni base can still drive to the stand as it is turned, and the turn
  // is tried there (refused there too, the person stands there). Standing here at once, a
  // participant beside the high table began the cloth's place 1.4 m from it (traced).
  if (!drive_first_ &&
      std::hypot(goal[0] - robot.odometry.x, goal[1] - robot.odometry.y) > kDriveTolerance) {
    drive_first_ = true;
    return;
  }
  stand_here();
}

bool ParticipantBody::making_headway(const core::BaseOdometry& base) {
  const std::array<double, 3>& g = *goal_;
  const double gap = std::hypot(g[0] - base.x, g[1] - base.y);
  // A detour leads away from the stand on purpose; turning on the spot travels nowhere.
  if (last_odometry_ && !detour_) {
    travelled_ += std::hypot(base.x - last_odometry_->x, base.y - last_odometry_->y);
  }
  last_odometry_ = base;
  if (gap < closest_ - kHeadway) {
    closest_ = gap;
    travelled_ = 0.0;
  }
  return travelled_ < kFruitlessTravel;
}

void ParticipantBody::reset_headway() {
  closest_ = std::numeric_limits<double>::infinity();
  travelled_ = 0.0;
  last_odometry_.reset();
}

void ParticipantBody::stand_here() {
  goal_.reset();
  detour_.reset();
  heading_.reset();
}

void ParticipantBody::look_at(const core::Vec3& p_W, double t, const core::RobotState& robot) {
  const core::BaseOdometry& base = robot.odometry;
  const Eigen::Vector3d d_W(p_W.x - base.x, p_W.y - base.y, p_W.z);
  const Eigen::Vector3d p_B = Eigen::AngleAxisd(-base.yaw, Eigen::Vector3d::UnitZ()) * d_W;
  const Eigen::Vector3d d = p_B - Eigen::Vector3d(0.05, 0.0, 1.17 + robot.torso);
  HeadAngles goal{std::atan2(d.y(), d.x()),
                  -(std::atan2(d.z(), std::hypot(d.x(), d.y())) + kPitchOffset)};
  const double pan_threshold =
      controller_.perception_coupling.activation_ratio * controller_.head.pan_max;
  if (motion_ == Motion::gaze_turn) {
    goal.yaw = turn_sign_ * (pan_threshold + kGazeMargin);
  } else if (coupled(modes_.base_rotation)) {
    goal.yaw = std::clamp(goal.yaw, -(pan_threshold - kGazeMargin), pan_threshold - kGazeMargin);
  }
  if (coupled(modes_.torso)) {
    // Eq. 2 reads tilt = elevation - offset against lambda * the tilt bounds.
    const core::PerceptionCouplingConfig& pc = controller_.perception_coupling;
    const double lo =
        pc.tilt_center + pc.activation_ratio * (controller_.head.tilt_min - pc.tilt_center);
    const double hi =
        pc.tilt_center + pc.activation_ratio * (controller_.head.tilt_max - pc.tilt_center);
    double tilt = std::clamp(-goal.pitch - kPitchOffset, lo + 0.05, hi - 0.05);
    if (motion_ == Motion::gaze_tilt) tilt = tilt_sign_ > 0.0 ? hi + kGazeMargin : lo - kGazeMargin;
    goal.pitch = -(tilt + kPitchOffset);
  }
  const bool deliberate = motion_ == Motion::gaze_turn || motion_ == Motion::gaze_tilt;
  const ParticipantProfile& neck = deliberate ? gaze_profile_ : profile_;
  const HeadAngles now = head_.angles(t);
  // Compared with where the neck can go (a clamped goal is not a new goal).
  const HeadAngles reachable = clamp_to_neck(neck, goal);
  const double change =
      std::hypot(reachable.yaw - head_.end.yaw, reachable.pitch - head_.end.pitch);
  if (change > 0.03 && (t >= head_.end_time() || deliberate || change > 0.3)) {
    head_ = plan_head_turn(neck, now, goal, t);
  }
}

std::string_view ParticipantBody::motion() const {
  constexpr std::array<std::string_view, 8> kNames{
      "none", "pad_turn", "pad_drive", "pad_torso", "gaze_turn", "gaze_tilt", "lift_push", "push"};
  return kNames[static_cast<std::size_t>(motion_)];
}

void ParticipantBody::write(double t, core::OperatorInput& input, HeadNoise& noise) {
  input.headset.tracked = true;
  input.headset.R_O_H = noise.step(head_.orientation(t));
  input.hands[core::index(core::Side::left)].touchpad = left_pad_.at(t);
  input.hands[core::index(core::Side::right)].touchpad = right_pad_.at(t);
}

}  // namespace bodyfollow::eval
