#include "bodyfollow/eval/participant.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <span>
#include <stdexcept>
#include <string_view>

#include "bodyfollow/core/eigen_conversions.hpp"
#include "bodyfollow/eval/human_head_turn.hpp"
#include "bodyfollow/eval/human_mode_chooser.hpp"
#include "bodyfollow/eval/human_random.hpp"
#include "bodyfollow/eval/human_reach.hpp"
#include "bodyfollow/eval/human_reaction.hpp"
#include "bodyfollow/eval/human_reclutch.hpp"
#include "bodyfollow/eval/human_touchpad.hpp"
#include "bodyfollow/eval/human_tremor.hpp"
#include "bodyfollow/eval/participant_body.hpp"
#include "bodyfollow/eval/participant_hand.hpp"

namespace bodyfollow::eval {
namespace {

// The steps of one object's plan, in order.
enum class Step : std::uint8_t {
  look,
  activate,
  go_to_object,
  ready,
  pre_grasp,
  line_up,
  grasp,
  close,
  lift,
  pull_back,
  stow,
  go_to_target,
  insert,
  lower,
  open,
  back_off,
  withdraw,
  fold,
  home,
  next,
};
constexpr std::array<std::string_view, 20> kStepNames{
    "look",  "activate", "go_to_object", "ready", "pre_grasp",    "line_up", "grasp",
    "close", "lift",     "pull_back",    "stow",  "go_to_target", "insert",  "lower",
    "open",  "back_off", "withdraw",     "fold",  "home",         "next"};

// Plan geometry (where a person puts the hand relative to the object), not human parameters.
constexpr double kGraspHeight = 0.10;       // m above the object's bottom
constexpr double kPadReach = 0.05;          // m the object's axis lies beyond the grasp frame
constexpr double kApproachDistance = 0.12;  // m in front of the grasp pose
constexpr double kHandBack = 0.40;  // m ahead of the base: an empty hand while the body moves
// m: lined up in front of a bottle, the hand is this close to the approach line: the open
// fingers (0.09 m apart) pass a bottle 0.064-0.072 m wide with 9-13 mm to spare on each side.
constexpr double kLineUpLateral = 0.008;
// m/s: the mean speed of the last reach in to the grasp, half the usual pace; at the usual
// pace the arm lagged 4-5 cm behind the hand there and its joint-limited catch-up swung the
// fingertips 2 cm sideways into the bottle.
constexpr double kGraspPace = 0.075;
constexpr double kFingerOpening = 0.09;    // m between the open fingers (tiago_facts: 2 x 0.045)
constexpr double kReleaseLift = 0.10;      // m the open hand rises off the object
constexpr double kWithdraw = 0.15;         // m the open hand backs out before homing
constexpr int kUprightTries = 3;           // re-aims of the upright turn before it is left out
constexpr double kUprightTolerance = 0.1;  // rad a held bottle may lean when set down
// m: a lowered bottle whose bottom is this near its place rests on it.
constexpr double kTouchDown = 0.005;
constexpr double kInsertAbove = 0.13;  // m a held bottle goes in above its place, then lowers
constexpr double kReach = 0.55;        // m from the base centre to the object's axis
constexpr double kLateral = 0.25;      // m the object stands to the hand's side
constexpr double kGripperWait = 1.0;   // s the fingers take to close or open
constexpr double kHomeWait = 3.0;      // s the arm takes to go home
constexpr double kArrive = 0.02;       // m: a waypoint is reached
// m: a waypoint where precision does not matter (lifted, pulled back, held, above the place,
// backing off) is left from this close once two corrections have not got nearer; the
// tracking IK can stop a centimetre or two short near the arm's limits.
constexpr double kLoose = 0.05;
// m: after every correction the hand is still this far from a waypoint: the arm is stuck, not
// short of reach (near the edge of the workspace it stops a centimetre or two short).
constexpr double kArmStuck = 0.10;
// The cloth's pinch grasp (docs/simulation.md, "Cloth: the pinch grasp"): the hand points
// straight down and closes across the cloth's near edge on its middle particle.
constexpr double kClothEdge = 0.12;      // m from the cloth's centre to its edge particles
constexpr double kPinchPadReach = 0.10;  // m the pad tips lie below the pointing-down frame
constexpr double kPinchAbove = 0.06;     // m above the pinch the hand comes down from
// m: the particle lies between the pads (0.05 m wide, open 0.09 m apart) within this
// horizontally, and the pads are down on the table within kPinchDown of where they aim.
constexpr double kPinchArrive = 0.015;
constexpr double kPinchDown = 0.004;
constexpr double kPinchTorso = 0.35;    // m: pointing down, the arm reaches 0.70 m ahead only here
constexpr double kPinchLift = 0.12;     // m: the hanging cloth (0.24 m) clears the table
constexpr double kPinchBack = 0.20;     // m toward the body before the base moves
constexpr double kPinchRelease = 0.28;  // m the pinched edge is let go above the target floor
constexpr double kPinchLateral = 0.15;  // m the cloth lies to the hand's side at the stand
// A grasp is seen to have missed when the object has not come up this much (m) while the hand
// rose at least twice as much (it lifts 4-12 cm); the hand opens and takes it again from the
// pre-grasp, this many times before the person gives up on the object (our choices).
constexpr double kSeenLifted = 0.01;
constexpr int kMaxRegrasps = 2;
constexpr int kMaxCorrections = 8;  // re-aims of one waypoint before moving the body
constexpr int kMaxBodyRetries = 3;  // body re-positionings for one waypoint

// How the hand takes one waypoint (hand_to).
struct Aim {
  bool best_effort = false;  // after two corrections, go on from within `loose` of it
  double loose = 1.0;        // m
  bool skippable = false;    // after two corrections, go on from wherever the hand is
  double arrive = kArrive;   // m: reached
  double vertical = 1.0;     // m: reached only this close in height too
  double lateral = 1.0;      // m: ... and this close across the approach, horizontally
  double pace = ParticipantHand::kRobotPace;  // m/s: the reach's mean speed at most
  double corridor = 0.0;  // m: the width the hand keeps to across the approach (0: none)
  // A turn (in B) of the hand's plan orientation: setting a leaning bottle down upright, or
  // keeping the gripper as it actually points while lining it up with the bottle.
  Eigen::Matrix3d turn_B = Eigen::Matrix3d::Identity();
};

// The turn of the hand, in B, that takes an object's axis (W) to vertical; none if it leans
// less than kUprightTolerance.
Eigen::Matrix3d upright_turn_B(const sim::Vec3& axis_W, double base_yaw) {
  const Eigen::Vector3d axis(axis_W[0], axis_W[1], axis_W[2]);
  if (!(axis.z() < std::cos(kUprightTolerance))) return Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d yaw =
      Eigen::AngleAxisd(base_yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return yaw.transpose() *
         Eigen::Quaterniond::FromTwoVectors(axis, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
         yaw;
}

Eigen::Vector3d to_base(const core::BaseOdometry& base, const core::Vec3& p_W) {
  const Eigen::Vector3d d(p_W.x - base.x, p_W.y - base.y, p_W.z);
  return Eigen::AngleAxisd(-base.yaw, Eigen::Vector3d::UnitZ()) * d;
}

core::Vec3 to_world(const core::BaseOdometry& base, const Eigen::Vector3d& p_B) {
  return core::to_vec3(Eigen::Vector3d(base.x, base.y, 0.0) +
                       Eigen::AngleAxisd(base.yaw, Eigen::Vector3d::UnitZ()) * p_B);
}

// The point seen (a cloth particle) nearest to `p` horizontally, at p's height; p if none.
core::Vec3 nearest_point_seen(std::span<const sim::Vec3> points, const core::Vec3& p) {
  core::Vec3 best = p;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (const sim::Vec3& q : points) {
    const double d2 = (q[0] - p.x) * (q[0] - p.x) + (q[1] - p.y) * (q[1] - p.y);
    if (d2 < best_d2) {
      best_d2 = d2;
      best = {q[0], q[1], p.z};
    }
  }
  return best;
}

}  // namespace

struct SimulatedParticipant::State {
  State(std::vector<ObjectTask> p, const std::string& i, const ParticipantProfile& pr,
        const core::ControllerConfig& c, double period, std::uint64_t seed)
      : plan(std::move(p)),
        interface(i),
        profile(pr),
        controller(c),
        rng(seed ^ 0x9e3779b97f4a7c15ULL),
        chooser(pr, seed ^ 0x51afd7ed558ccd1dULL),
        hand_noise(pr, period, seed ^ 0x2545f4914f6cdd1dULL),
        head_noise(pr, seed ^ 0x94d049bb133111ebULL),
        hand(pr, rng),
        body(pr, c, rng) {
    action.modes = i == "choice" ? chooser.modes() : interface_modes_of(i);
    for (core::HandController& h : action.input.hands) {
      h.tracked = true;
      h.X_O_C = {{0.3, 0.0, 1.0}, {}};
    }
    action.input.headset.tracked = true;
  }

  static core::ChannelModes interface_modes_of(const std::string& i) {
    return core::all_channels(i == "baseline" ? core::ChannelMode::baseline
                                              : core::ChannelMode::coupled);
  }

  void enter(Step s, double t) {
    step = s;
    step_started = t;
    corrections = 0;
    waypoint_set = false;
    rehomed = false;
    place_planned = false;
    upright_dropped = false;
  }

  std::vector<ObjectTask> plan;
  std::string interface;
  ParticipantProfile profile;
  core::ControllerConfig controller;
  HumanRandom rng;
  ModeChooser chooser;
  HandNoise hand_noise;
  HeadNoise head_noise;
  ParticipantHand hand;
  ParticipantBody body;
  std::vector<Footprint> furniture;
  std::size_t current = 0;
  Step step = Step::look;
  double step_started = 0.0;
  double ready_at = 0.0;  // s: the reaction to the last event is over
  int corrections = 0;
  int body_retries = 0;
  int regrasps = 0;             // this object: grasps taken again after a miss
  double grasped_z = 0.0;       // W: the object's bottom when the hand closed on it
  double grasped_hand_z = 0.0;  // B: the end effector's height then
  bool rehomed = false;         // this waypoint: the stuck arm was sent home and taken again
  bool retake = false;          // ... and is still to be taken again (the grip pressed)
  bool waypoint_set = false;
  bool place_planned = false;  // stow: the place and its stand are chosen
  // The homed grasp frames, B, torso at 0 (none: not given, the arm is homed from the withdraw).
  std::optional<std::array<core::Vec3, 2>> home_B;
  core::Vec3 fold_W{};  // fold: the homed grasp frame now, W
  bool started = false;
  core::Side side = core::Side::right;
  // Lower: the turn of the hand (B) that sets the held bottle upright, and whether it was left
  // out as out of the arm's reach.
  Eigen::Matrix3d upright_B = Eigen::Matrix3d::Identity();
  bool upright_dropped = false;
  // Line-up and grasp: the turn from the planned grasp orientation to where the gripper
  // actually pointed at the pre-grasp (B).
  Eigen::Matrix3d line_up_B = Eigen::Matrix3d::Identity();
  core::Vec3 grasp_W{};    // grasp frame at the grasp, W
  core::Vec3 line_up_W{};  // grasp frame lined up in front of the bottle, W
  core::Vec3 approach{};   // unit, horizontal: the robot's heading at the grasp
  core::Vec3 place_W{};    // grasp frame at the release, W
  core::Vec3 place_approach{};
  // Stow: how high (B) the hand must stay, within kLoose of where it holds the object, for
  // the object to pass over its target's rim on the way to the stand (no rim: none).
  double carry_z = ParticipantBody::kNoCarryHeight;
  std::array<double, 3> stand{};
  std::string failure;
  ParticipantAction action;
};

SimulatedParticipant::SimulatedParticipant(std::vector<ObjectTask> plan,
                                           const std::string& interface,
                                           const ParticipantProfile& profile,
                                           const core::ControllerConfig& controller, double period,
                                           std::uint64_t seed) {
  if (interface != "baseline" && interface != "coupled" && interface != "choice") {
    throw std::runtime_error("unknown interface '" + interface + "' (baseline, coupled or choice)");
  }
  s_ = std::make_unique<State>(std::move(plan), interface, profile, controller, period, seed);
}

SimulatedParticipant::~SimulatedParticipant() = default;

void SimulatedParticipant::set_home_hands(const std::array<core::Vec3, 2>& p_B_at_torso_0) {
  s_->home_B = p_B_at_torso_0;
}

void SimulatedParticipant::set_furniture(std::vector<Footprint> furniture) {
  s_->furniture = std::move(furniture);
  s_->body.set_furniture(s_->furniture);
}

const ParticipantAction& SimulatedParticipant::act(const ParticipantView& view) {
  State& s = *s_;
  if (finished()) return s.action;
  const double t = view.t;
  const core::RobotState& robot = view.robot;
  const core::BaseOdometry& base = robot.odometry;
  const ObjectTask& task = s.plan[s.current];
  const core::Vec3 object = bottom_from_centre(task, view.object_centres[task.index]);
  if (!s.started) {
    s.started = true;
    s.enter(Step::look, t);
    s.ready_at = t + sample_simple_reaction_s(s.profile, s.rng);
  }

  // Where the person looks: the object until it is lifted, then the place.
  const bool carrying = s.step >= Step::stow && s.step <= Step::lower;
  const core::Vec3 gaze_W =
      carrying ? s.place_W : core::Vec3{object.x, object.y, object.z + kGraspHeight};
  // The cloth is pinched from above (the hand points down, its fingers closing along the
  // approach, across the cloth's edge); a bottle is grasped from the side.
  // Once off the table the pinching hand turns level, as a bottle is held (the fingers closing
  // sideways): a level hand reaches farther over the target. (Level with the fingers closing
  // vertically, the particle resting on the lower pad, 12 of 24 cloth-only trials completed
  // against 16 of 24: the cloth fell beside the table more often.)
  const bool pinch = task.kind == sim::ObjectKind::cloth;
  const bool pointing_down = pinch && s.step <= Step::pull_back;
  const auto goal_B = [&](const core::Vec3& p_W, const core::Vec3& a_W,
                          const Eigen::Matrix3d& turn_B) {
    const Eigen::Vector3d p = to_base(base, p_W);
    const double yaw = std::atan2(a_W.y, a_W.x) - base.yaw;
    Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    if (pointing_down) {
      // Grasp x (approach) down, y (closing) along the heading, z = x × y; the left hand
      // mirrors the right (its y against the heading: the same pinch, the two fingers
      // swapped), as the arms are mirror images of each other.
      const double c = std::cos(yaw), sn = std::sin(yaw);
      const double m = s.side == core::Side::left ? -1.0 : 1.0;
      R.col(0) = Eigen::Vector3d(0.0, 0.0, -1.0);
      R.col(1) = Eigen::Vector3d(m * c, m * sn, 0.0);
      R.col(2) = Eigen::Vector3d(m * sn, -m * c, 0.0);
    }
    R = turn_B * R;
    return core::Pose{core::to_vec3(p), core::to_quat(Eigen::Quaterniond(R))};
  };
  // Where the grasp frame goes for the grasp: beside a bottle's axis at grasp height, or
  // above the cloth's near edge with the pad tips on the table (the safety layer stops them
  // safety.end_effectors.touch_clearance above it, where the pads cover the particle).
  const auto grasp_point = [&](const core::Vec3& a) {
    if (pinch) {
      // Over the particle nearest to where the near edge's middle would be on a flat cloth
      // square to the approach: the person sees the cloth and pinches the particle as it lies.
      // (Aimed at that point itself, a cloth turned by 20 degrees had its particle 4 cm off
      // along the closing fingers, and three pinches closed beside it: seed 1, participant 1.)
      core::Vec3 p{object.x - kClothEdge * a.x, object.y - kClothEdge * a.y,
                   object.z + kPinchPadReach};
      if (task.index < view.object_points.size()) {
        p = nearest_point_seen(view.object_points[task.index], p);
      }
      return p;
    }
    return core::Vec3{object.x - kPadReach * a.x, object.y - kPadReach * a.y,
                      object.z + kGraspHeight};
  };
  // How high the hand lifts the object, and how far it pulls it back toward the body.
  const double lift = pinch ? kPinchLift : task.covered ? 0.04 : 0.10;
  const double pull = pinch ? kPinchBack : task.covered ? 0.22 : 0.0;
  const auto start_body = [&](const std::array<double, 3>& pose) {
    s.stand = pose;
    s.body.start(pose, t);
  };

  const bool holding = s.step >= Step::lift && s.step <= Step::lower;
  // The display shows this arm going home (after a menu press, until it is there).
  const bool arm_homing = view.arm_modes[core::index(s.side)] == core::ArmMode::homing;
  // The plan found no way on with this object: "gave_up:<object> <why>".
  const auto give_up = [&](std::string_view why) {
    s.failure = "gave_up:" + task.object + " " + std::string(why);
  };
  // A waypoint of the hand: reached, or re-aimed, or (unreachable from here) the body moves.
  const auto hand_to = [&](const core::Vec3& p_W, const core::Vec3& a_W, Step next,
                           const Aim& aim = {}) {
    const core::Pose goal = goal_B(p_W, a_W, aim.turn_B);
    // Horizontal and across the approach, in B.
    const Eigen::Vector3d across = (Eigen::AngleAxisd(-base.yaw, Eigen::Vector3d::UnitZ()) *
                                    Eigen::Vector3d(-a_W.y, a_W.x, 0.0))
                                       .normalized();
    const Corridor corridor{core::to_vec3(across), aim.corridor};
    if (s.retake) {  // sent home: take the arm again first, once it is there
      if (arm_homing) return;
      if (!s.hand.active()) {
        if (!s.hand.pressing(t)) s.hand.press_grip(t);
        return;
      }
      s.retake = false;
    }
    if (!s.waypoint_set) {
      s.hand.reach(goal, t, robot, aim.pace, corridor);
      s.waypoint_set = true;
    }
    if (!s.hand.settled(t)) return;
    const Eigen::Vector3d miss =
        core::to_eigen(goal.p) - core::to_eigen(robot.arms[core::index(s.side)].X_B_EE.p);
    const double error = miss.norm();
    const double sideways = std::abs(miss.dot(across));
    if (error <= aim.arrive && std::abs(miss.z()) <= aim.vertical && sideways <= aim.lateral) {
      s.body_retries = 0;
      s.enter(next, t);
      s.ready_at = t + sample_simple_reaction_s(s.profile, s.rng);
    } else if (s.corrections >= 2 && (aim.skippable || (aim.best_effort && error <= aim.loose))) {
      s.enter(next, t);  // close enough to go on from, or not needed
    } else if (s.corrections < kMaxCorrections) {
      ++s.corrections;
      s.hand.reach(goal, t + s.profile.correction_latency_s, robot, aim.pace, corridor);
    } else if (!s.rehomed && !holding && error > kArmStuck) {
      // The arm has not followed the hand at all: the IK is caught in a posture it cannot
      // leave toward this pose (the hand pointing down, from an arm folded another way).
      // Home it, take it again and aim anew from there, as an operator resets a tangled arm.
      s.rehomed = true;
      s.retake = true;
      s.hand.press_menu(t);
      s.ready_at = t + kHomeWait;
      s.corrections = 0;
      s.waypoint_set = false;
    } else if (s.body_retries < kMaxBodyRetries) {
      // Out of reach from here: step the body toward the waypoint, then aim again. An empty
      // hand comes back toward the body first (the body moves once it is there): left
      // stretched out toward a bottle, its fingers met it as the base drove up (traced:
      // knocked_over:bottle_2 during go_to_object).
      ++s.body_retries;
      if (!holding) {
        core::Pose back = robot.arms[core::index(s.side)].X_B_EE;
        back.p.x = std::min(back.p.x, kHandBack);
        s.hand.reach(back, t + s.profile.correction_latency_s, robot);
      }
      s.body.nudge_toward(goal.p, robot, t);
      s.corrections = 0;
      s.waypoint_set = false;
    } else {
      give_up(kStepNames[static_cast<int>(s.step)]);
    }
  };

  s.body.set_carrying(holding,
                      s.step == Step::go_to_target ? s.carry_z : ParticipantBody::kNoCarryHeight);
  s.body.begin_tick(t, robot, view.safety, s.action.modes, s.hand);
  if (t >= s.ready_at && !s.body.busy()) {
    switch (s.step) {
      case Step::look:
        if (s.body.head_settled(t)) s.enter(Step::activate, t);
        break;
      case Step::activate: {
        // The hand on the object's side; the arm takes the controller.
        // Chosen once, before the grip: an object dead ahead must not flip the choice between
        // ticks as the base settles (the grip would latch one arm and the hand drive the other).
        if (!s.hand.active() && !s.hand.pressing(t)) {
          const Eigen::Vector3d p = to_base(base, object);
          s.side = p.y() >= 0.0 ? core::Side::left : core::Side::right;
          s.hand.set_side(s.side);
        }
        if (!s.hand.active()) {
          s.hand.press_grip(t);
        } else if (!s.hand.pressing(t)) {
          const double lateral = pinch ? kPinchLateral : kLateral;
          start_body(s.body.best_stand(task.support, object, kReach,
                                       s.side == core::Side::left ? lateral : -lateral));
          s.enter(Step::go_to_object, t);
        }
        break;
      }
      case Step::go_to_object:
        // Standing: the grasp is approached along the robot's heading.
        s.approach = {std::cos(base.yaw), std::sin(base.yaw), 0.0};
        s.grasp_W = grasp_point(s.approach);
        // The torso to the grasp's height first; for a pinch as high as it goes (the arm
        // pointing down reaches farthest from a high shoulder).
        s.body.raise_for(pinch ? ParticipantBody::hand_high(kPinchTorso) : s.grasp_W.z);
        s.enter(Step::ready, t);
        break;
      case Step::ready: {
        // The hand up to the grasp height near the body first, then out to the object: the
        // safety layer holds a wrist that comes at a table's edge from below its top.
        const double lateral = s.side == core::Side::left ? 0.25 : -0.25;
        hand_to({base.x + 0.36 * s.approach.x - lateral * s.approach.y,
                 base.y + 0.36 * s.approach.y + lateral * s.approach.x,
                 s.grasp_W.z + (pinch ? kPinchAbove : 0.0)},
                s.approach, Step::pre_grasp, {.best_effort = true});
        break;
      }
      case Step::pre_grasp:
        if (!s.waypoint_set) s.grasp_W = grasp_point(s.approach);
        if (pinch) {  // right above the pinch
          hand_to({s.grasp_W.x, s.grasp_W.y, s.grasp_W.z + kPinchAbove}, s.approach, Step::grasp);
        } else {  // in front of the object
          hand_to({s.grasp_W.x - kApproachDistance * s.approach.x,
                   s.grasp_W.y - kApproachDistance * s.approach.y, s.grasp_W.z},
                  s.approach, Step::line_up);
        }
        break;
      case Step::line_up: {
        // The person sees where the open gripper actually points (the arm may not take the
        // hand's orientation exactly) and lines it up with the bottle: the hand keeps the
        // gripper as it is, and the grasp is approached along its pointing axis.
        if (!s.waypoint_set) {
          const core::Pose& ee = robot.arms[core::index(s.side)].X_B_EE;
          const Eigen::Matrix3d actual_B = core::to_eigen(ee.q).toRotationMatrix();
          const core::Pose planned = goal_B(s.grasp_W, s.approach, Eigen::Matrix3d::Identity());
          s.line_up_B = actual_B * core::to_eigen(planned.q).toRotationMatrix().transpose();
          const Eigen::Vector3d x_W =
              Eigen::AngleAxisd(base.yaw, Eigen::Vector3d::UnitZ()) * actual_B.col(0);
          const Eigen::Vector3d axis(object.x, object.y, object.z + kGraspHeight);
          s.grasp_W = core::to_vec3(axis - kPadReach * x_W);
          s.line_up_W = core::to_vec3(axis - (kPadReach + kApproachDistance) * x_W);
        }
        hand_to(s.line_up_W, s.approach, Step::grasp,
                {.lateral = kLineUpLateral, .turn_B = s.line_up_B});
        break;
      }
      case Step::grasp:
        // Aimed where the object stood at the pre-grasp: a person does not chase an object
        // the fingers nudge; they close the hand around it. A pinch needs the pads down on
        // the table: re-aimed until they are.
        if (pinch) {
          hand_to(s.grasp_W, s.approach, Step::close,
                  {.arrive = kPinchArrive, .vertical = kPinchDown});
        } else {
          // Between the open fingers: the gap they leave on either side of the object.
          hand_to(s.grasp_W, s.approach, Step::close,
                  {.best_effort = true,
                   .pace = kGraspPace,
                   .corridor = kFingerOpening - 2.0 * sim::object_shape(task.kind).radius,
                   .turn_B = s.line_up_B});
        }
        break;
      case Step::close:
      case Step::open:
        if (!s.waypoint_set) {
          s.hand.press_trigger(t);
          s.waypoint_set = true;
          if (s.step == Step::close) {
            s.grasped_z = object.z;
            s.grasped_hand_z = robot.arms[core::index(s.side)].X_B_EE.p.z;
          }
        } else if (t - s.step_started >= kGripperWait) {
          s.enter(s.step == Step::close ? Step::lift : Step::back_off, t);
        }
        break;
      case Step::lift:
        hand_to({s.grasp_W.x, s.grasp_W.y, s.grasp_W.z + lift}, s.approach, Step::pull_back,
                {.best_effort = true, .loose = kLoose});
        break;
      case Step::pull_back:
        if (!s.waypoint_set && object.z < s.grasped_z + kSeenLifted &&
            robot.arms[core::index(s.side)].X_B_EE.p.z > s.grasped_hand_z + 2.0 * kSeenLifted) {
          // The object stayed where it was as the hand rose (the display shows it): the
          // grasp missed. Traced: a cloth pinch closed beside the particle, and the empty hand
          // was carried to the low table and "placed" there; the trial ended with the cloth
          // on the high table. Open, and take it again from the pre-grasp.
          if (s.regrasps >= kMaxRegrasps) {
            give_up("grasp missed");
            break;
          }
          ++s.regrasps;
          s.hand.press_trigger(t);
          s.enter(Step::pre_grasp, t);
          s.ready_at = t + kGripperWait + sample_simple_reaction_s(s.profile, s.rng);
          break;
        }
        // From under a board: until the fingertips are clear of its front edge; the cloth:
        // off the table, so that it hangs clear of everything when the base turns.
        hand_to({s.grasp_W.x - pull * s.approach.x, s.grasp_W.y - pull * s.approach.y,
                 s.grasp_W.z + lift},
                s.approach, Step::stow, {.best_effort = true, .loose = kLoose});
        break;
      case Step::stow: {
        // Plan the place from here, then hold the object close and high enough to pass over
        // the target's edge while the body moves.
        const double lifted = s.grasp_W.z + lift;
        if (!s.place_planned) {
          const auto [pose, edge] = s.body.best_place_stand(
              task, kReach, s.side == core::Side::left ? kLateral : -kLateral);
          s.stand = pose;
          s.place_approach = {std::cos(pose[2]), std::sin(pose[2]), 0.0};
          const core::Vec3 p = place_point(task, edge, {pose[0], pose[1]});
          // The level pinching hand holds the particle at its pad tips, kPinchPadReach ahead.
          s.place_W =
              pinch ? core::Vec3{p.x - kPinchPadReach * s.place_approach.x,
                                 p.y - kPinchPadReach * s.place_approach.y, p.z + kPinchRelease}
                    : core::Vec3{p.x - kPadReach * s.place_approach.x,
                                 p.y - kPadReach * s.place_approach.y, p.z + kGraspHeight};
          // The torso to the place's height first, while the object is held where it was
          // lifted to (the hand rises with the torso).
          s.body.raise_for(s.place_W.z + 0.04);
          s.place_planned = true;
          break;
        }
        // High enough to pass over the target's edge, inside the workspace region (so the
        // body does not move by it), and never lower than it was lifted (the object would
        // meet its support's edge); no higher than the arm comfortably reaches, except over a
        // container's rim: the base carries the object over it on its way to the stand
        // (traced: a bottle held below the wall organizer's rim was pushed into its wall).
        const double over_edge = s.place_W.z + 0.06;
        const bool rim = task.release_z > task.p_W_place.z;
        const double ceiling = ParticipantBody::hand_high(robot.torso) + 0.02;
        const double z =
            std::min(rim ? std::max(ceiling, over_edge) : ceiling, std::max(lifted, over_edge));
        s.carry_z = rim ? z - kLoose : ParticipantBody::kNoCarryHeight;
        // 0.5 m ahead: nearer the body at shoulder height the arm folds against its limits.
        const Eigen::Vector3d held(0.50, s.side == core::Side::left ? 0.2 : -0.2, z);
        // Held, not placed: a few centimetres off is enough.
        hand_to(to_world(base, held), s.approach, Step::go_to_target,
                {.best_effort = true, .loose = kLoose});
        if (s.step == Step::go_to_target) start_body(s.stand);
        break;
      }
      case Step::go_to_target:
        s.enter(Step::insert, t);
        break;
      case Step::insert:
        hand_to({s.place_W.x, s.place_W.y, s.place_W.z + (pinch ? 0.04 : kInsertAbove)},
                s.place_approach, Step::lower,
                {.best_effort = true,
                 .loose = kLoose,
                 .pace = pinch ? ParticipantHand::kRobotPace : kGraspPace});
        break;
      case Step::lower:
        if (!pinch && s.waypoint_set && object.z <= task.release_z + kTouchDown) {
          // The bottle has come down on its place: the person lets go now rather than press
          // on. Pressed on, a bottle that touched down at a lean (the arm tilting the hand on
          // the way down) pivoted further in the grasp and was let go past its balance.
          s.hand.hold();
          s.enter(Step::open, t);
          s.ready_at = t + sample_simple_reaction_s(s.profile, s.rng);
          break;
        }
        if (s.waypoint_set && s.corrections >= kUprightTries && !s.upright_B.isIdentity()) {
          // The arm cannot turn the hand that far here: set the bottle down as it leans.
          s.upright_B.setIdentity();
          s.upright_dropped = true;
          s.corrections = 0;
          s.waypoint_set = false;
        }
        if (!s.waypoint_set && !s.upright_dropped) {
          // The person sees the held bottle lean (it pivoted in the grasp on the way) and
          // sets it down upright.
          const bool seen = !pinch && task.index < view.object_axes.size();
          s.upright_B = seen ? upright_turn_B(view.object_axes[task.index], base.yaw)
                             : Eigen::Matrix3d::Identity();
        }
        // Released from a little above if the arm stops short: the object drops that far.
        hand_to(s.place_W, s.place_approach, Step::open,
                {.best_effort = true, .loose = 0.03, .turn_B = s.upright_B});
        break;
      case Step::back_off:
        // The cloth fell from kPinchRelease above the table: the open hand is clear of it
        // already, and the arm goes home after the withdraw. A back-off or withdraw the arm
        // cannot reach from here (the hand near the body, turned to a heading the base did not
        // take) is not needed; traced: participants stuck on either gave up with the cloth in
        // its target.
        hand_to({s.place_W.x, s.place_W.y, s.place_W.z + kReleaseLift}, s.place_approach,
                Step::withdraw, {.best_effort = true, .loose = kLoose, .skippable = pinch});
        break;
      case Step::withdraw:
        hand_to({s.place_W.x - kWithdraw * s.place_approach.x,
                 s.place_W.y - kWithdraw * s.place_approach.y, s.place_W.z + kReleaseLift},
                s.place_approach, s.home_B ? Step::fold : Step::home,
                {.best_effort = true, .loose = kLoose, .skippable = pinch});
        break;
      case Step::fold: {
        // The hand back in front of the body where the arm rests before the menu press: the
        // robot's homing goes the straight way in joint space, which from a hand stretched
        // over a table swept the arm down onto it (traced: the homing arm stuck on the low
        // table beside bottle_2, pressing the robot round until the bottle fell). From near
        // its rest the arm has little left to fold.
        if (!s.waypoint_set) {
          const core::Vec3& h = (*s.home_B)[core::index(s.side)];
          // (Rotated by hand, not by to_world: the study's tables were measured with this
          // arithmetic, and to_world's differs in the last bits, which a trial amplifies.)
          const double c = std::cos(base.yaw), sn = std::sin(base.yaw);
          s.fold_W = {base.x + c * h.x - sn * h.y, base.y + sn * h.x + c * h.y, h.z + robot.torso};
        }
        hand_to(s.fold_W, s.place_approach, Step::home,
                {.best_effort = true, .loose = kLoose, .skippable = true});
        break;
      }
      case Step::home:
        if (!s.waypoint_set) {
          s.hand.press_menu(t);
          s.waypoint_set = true;
        } else if (t - s.step_started >= kHomeWait && !arm_homing) {
          // The display shows the arm still going home (a long way back, at arms.home_speed,
          // takes longer than kHomeWait): the person waits for it. Taken again on the way, the
          // arm was stopped mid-swing beside the next object (traced: knocked_over:bottle_2).
          s.enter(Step::next, t);
        }
        break;
      case Step::next:
        ++s.current;
        s.regrasps = 0;
        s.enter(Step::look, t);
        s.ready_at = t + sample_simple_reaction_s(s.profile, s.rng);
        if (s.interface == "choice") {
          (void)s.chooser.at_subtask_boundary();
          s.action.modes = s.chooser.modes();
        }
        break;
    }
  }
  if (!s.failure.empty()) s.current = s.plan.size();

  // Devices this tick.
  s.body.look_at(gaze_W, t, robot);
  core::HandController& h = s.action.input.hands[core::index(s.side)];
  const core::Vec3 noise = s.hand_noise.step();
  s.hand.write(t, robot, noise, h);
  s.body.write(t, s.action.input, s.head_noise);
  return s.action;
}

bool SimulatedParticipant::finished() const {
  return s_->current >= s_->plan.size();
}
const std::string& SimulatedParticipant::failure() const {
  return s_->failure;
}
std::size_t SimulatedParticipant::current() const {
  return s_->current;
}
const std::vector<ObjectTask>& SimulatedParticipant::plan() const {
  return s_->plan;
}
std::string_view SimulatedParticipant::body_motion() const {
  return s_->body.motion();
}
const ParticipantBody& SimulatedParticipant::body() const {
  return s_->body;
}
core::Side SimulatedParticipant::hand() const {
  return s_->side;
}

std::string_view SimulatedParticipant::activity() const {
  if (finished()) return s_->failure.empty() ? "done" : "failed";
  if (s_->body.busy()) return s_->step < Step::stow ? "go_to_object" : "go_to_target";
  return kStepNames[static_cast<std::size_t>(s_->step)];
}

}  // namespace bodyfollow::eval
