// A trial's timeline, for finding why a simulated participant fails (issue 9): runs one
// trial like the study does and prints, every `period` simulated seconds and whenever the
// participant's activity changes, what the participant does, where the base, torso and the
// active hand are, where the hand is asked to go, where the object is, and what the safety
// layer and the IK did.
//   trial_trace <task> <interface> <seed> [period_s [participant_seed]]
//   e.g. trial_trace organizing coupled 3
// BODYFOLLOW_TRACE_CONTACTS=<step> (e.g. grasp, back_off) also prints the object's contacts
// during that step of the participant's plan; BODYFOLLOW_TRACE_OBJECT=<name> those of another
// object instead (bottle_2 while the arm goes home from the cloth); BODYFOLLOW_TRACE_STAND=1
// where the body is driving (its stand, detour and heading); BODYFOLLOW_TRACE_PARTICLES=<step>
// the cloth's particles and the grasp frame as that step begins.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>

#include "bodyfollow/eval/participant_body.hpp"
#include "bodyfollow/eval/participant_profile.hpp"
#include "bodyfollow/eval/study_protocol.hpp"
#include "bodyfollow/eval/trial_runner_loop.hpp"
#include "data_paths.hpp"

namespace {

// The base directions the safety layer refuses, as letters (F B L R; - for none).
std::string blocked_directions(const bodyfollow::core::MotionBlocks& b) {
  std::string out;
  if (b.forward) out += 'F';
  if (b.backward) out += 'B';
  if (b.left) out += 'L';
  if (b.right) out += 'R';
  return out.empty() ? "-" : out;
}

// Which base directions are refused and what the base filter did (d damped, s stopped,
// f fallback).
std::string base_filter(const bodyfollow::core::SafetyReport& safety) {
  std::string out = blocked_directions(safety.blocks);
  if (safety.base.damped) out += " d";
  if (safety.base.stopped) out += " s";
  if (safety.base.fallback) out += " f";
  return out;
}

// Every contact of the object with something other than the furniture, with the measured
// grasp frame (W position, B x and y axes) and the two finger joints: where an open finger
// meets the bottle, and why.
void print_contacts(bodyfollow::eval::TrialLoop& loop, double t) {
  using namespace bodyfollow;
  const mjModel& m = loop.robot().model();
  const mjData& d = loop.robot().data();
  const auto& plan = loop.participant().plan();
  const std::size_t i = std::min(loop.participant().current(), plan.size() - 1);
  // A cloth is many bodies (cloth_B0_0, ...): every body named after the object is its.
  // BODYFOLLOW_TRACE_OBJECT names another object to watch (one the arm may hit on the way).
  const char* watched = std::getenv("BODYFOLLOW_TRACE_OBJECT");
  const std::string object = watched != nullptr ? std::string(watched) : plan[i].object;
  const auto is_object = [&](int b) {
    const char* n = mj_id2name(&m, mjOBJ_BODY, b);
    return n != nullptr && std::string_view(n).substr(0, object.size()) == object;
  };
  const core::Side side = loop.participant().hand();
  const std::string gripper = side == core::Side::left ? "gripper_left_" : "gripper_right_";
  const auto finger = [&](const char* which) {
    const int j = mj_name2id(&m, mjOBJ_JOINT, (gripper + which + "_finger_joint").c_str());
    return j >= 0 ? d.qpos[m.jnt_qposadr[j]] : std::nan("");
  };
  const session::SessionTick& tick = loop.last_tick();
  const core::Pose& ee = tick.robot.arms[core::index(side)].X_B_EE;
  const Eigen::Matrix3d R = Eigen::Quaterniond(ee.q.w, ee.q.x, ee.q.y, ee.q.z).toRotationMatrix();
  const core::BaseOdometry& o = tick.robot.odometry;
  const double c = std::cos(o.yaw), s = std::sin(o.yaw);
  for (int k = 0; k < d.ncon; ++k) {
    const mjContact& con = d.contact[k];
    const int b1 = m.geom_bodyid[con.geom1], b2 = m.geom_bodyid[con.geom2];
    if (!is_object(b1) && !is_object(b2)) continue;
    const int other = is_object(b1) ? b2 : b1;
    if (other == 0 || is_object(other)) continue;  // the furniture (world body) it stands on
    const char* name = mj_id2name(&m, mjOBJ_BODY, other);
    std::printf(
        "  contact %6.2f %s at %.3f %.3f %.3f dist %.4f | fingers %.4f %.4f | grasp frame W %.3f "
        "%.3f %.3f x_B %.3f %.3f %.3f y_B %.3f %.3f %.3f\n",
        t, name ? name : "?", con.pos[0], con.pos[1], con.pos[2], con.dist, finger("right"),
        finger("left"), o.x + c * ee.p.x - s * ee.p.y, o.y + s * ee.p.x + c * ee.p.y, ee.p.z,
        R(0, 0), R(1, 0), R(2, 0), R(0, 1), R(1, 1), R(2, 1));
  }
}

// A cloth's particles in W (as the task monitor sees them) and the grasp frame, when a step
// begins: where a pinch closes against where the particles lie.
void print_particles(bodyfollow::eval::TrialLoop& loop, double t) {
  using namespace bodyfollow;
  const auto& plan = loop.participant().plan();
  const std::size_t object = plan[std::min(loop.participant().current(), plan.size() - 1)].index;
  const core::Side side = loop.participant().hand();
  const core::Pose& ee = loop.last_tick().robot.arms[core::index(side)].X_B_EE;
  const core::BaseOdometry& o = loop.last_tick().robot.odometry;
  const double c = std::cos(o.yaw), s = std::sin(o.yaw);
  std::printf("  particles %6.2f grasp frame W %.3f %.3f %.3f:", t, o.x + c * ee.p.x - s * ee.p.y,
              o.y + s * ee.p.x + c * ee.p.y, ee.p.z);
  for (const sim::Vec3& p : loop.monitor().object_points(object)) {
    std::printf(" (%.3f %.3f %.3f)", p[0], p[1], p[2]);
  }
  std::printf("\n");
}

// What an alerted elbow is near: (f)urniture or (l)aser point, its index, the clearance.
std::string elbow_obstacle(const bodyfollow::core::ElbowReport& elbow) {
  if (!elbow.alert) return "";
  char text[48];
  std::snprintf(text, sizeof text, "(%c%d %.3f)",
                elbow.source == bodyfollow::core::ObstacleSource::laser ? 'l' : 'f', elbow.index,
                elbow.clearance);
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace bodyfollow;
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s <task> <interface> <seed> [period_s [participant_seed]]\n",
                 argv[0]);
    return 2;
  }
  eval::TrialSpec spec;
  spec.scene = argv[1];
  spec.interface = argv[2];
  spec.phase = spec.interface == "choice" ? "II" : "I";
  spec.seed = std::strtoull(argv[3], nullptr, 10);
  spec.participant = static_cast<int>(spec.seed);
  // A study trial: its trial seed and its participant's seed (trials.csv, participants.csv).
  const std::uint64_t profile_seed = argc > 5 ? std::strtoull(argv[5], nullptr, 10) : spec.seed;
  spec.profile = eval::sample_participant_profile(profile_seed);
  if (spec.phase == "II") spec.time_limit_s = eval::StudyProtocolOptions{}.phase_two_time_limit_s;
  const double period = argc > 4 ? std::atof(argv[4]) : 1.0;
  spec.data_dir = app::data_dir();
  spec.log_path = std::filesystem::temp_directory_path() / "trial_trace.bflog";
  std::filesystem::remove(spec.log_path);
  eval::TrialLoop loop(spec);
  const char* contacts_env = std::getenv("BODYFOLLOW_TRACE_CONTACTS");
  const std::string contacts = contacts_env ? std::string(contacts_env) + "/" : std::string();
  const char* particles_env = std::getenv("BODYFOLLOW_TRACE_PARTICLES");
  const std::string particles = particles_env ? std::string(particles_env) + "/" : std::string();
  std::string last_activity;
  double next_print = 0.0;
  std::printf(
      "#   t activity/motion      base x     y   yaw torso | hand(B) x     y     z | target(B) x   "
      "  y     z | object(W) x     y     z | ik rot_err ee  elbow base_clr stop | C "
      "controller | v base asked -> let through | tilt (rad) of the object and of the hand's z "
      "axis | torso down_blocked, the other hand's end-effector contact/box\n");
  while (loop.step()) {
    const session::SessionTick& tick = loop.last_tick();
    const double t = loop.elapsed();
    const std::string activity = std::string(loop.participant().activity()) + "/" +
                                 std::string(loop.participant().body_motion());
    if (!contacts.empty() && activity.rfind(contacts, 0) == 0) print_contacts(loop, t);
    if (!particles.empty() && activity != last_activity && activity.rfind(particles, 0) == 0) {
      print_particles(loop, t);
    }
    if (t + 1e-9 < next_print && activity == last_activity) continue;
    next_print = t + period;
    last_activity = activity;
    const auto side = core::index(loop.participant().hand());
    const core::Pose& ee = tick.robot.arms[side].X_B_EE;
    const core::Pose& target = tick.commands.arms[side].X_B_EE_target;
    const auto& plan = loop.participant().plan();
    const std::size_t i = std::min(loop.participant().current(), plan.size() - 1);
    const auto object = loop.monitor().object_positions()[plan[i].index];
    const auto axis = loop.monitor().object_axes()[plan[i].index];
    const core::SafetyReport& safety = tick.safety;
    std::printf(
        "%5.1f %-20s %6.2f %5.2f %5.2f %5.3f | %5.2f %5.2f %5.2f | %5.2f %5.2f %5.2f | %5.2f "
        "%5.2f %5.2f | %d %.3f %d/%.2f %d%s %5.2f %d%s | C %5.2f %5.2f %5.2f%s | v %5.2f %5.2f "
        "%5.2f -> %5.2f %5.2f %5.2f %s | tilt %.2f hand %.2f | torso%s other hand %d/box %d\n",
        t, activity.c_str(), tick.robot.odometry.x, tick.robot.odometry.y, tick.robot.odometry.yaw,
        tick.robot.torso, ee.p.x, ee.p.y, ee.p.z, target.p.x, target.p.y, target.p.z, object[0],
        object[1], object[2], static_cast<int>(tick.ik[side].status),
        tick.ik[side].orientation_error, static_cast<int>(safety.arms[side].end_effector.contact),
        safety.arms[side].end_effector.removed, safety.arms[side].elbow.alert ? 1 : 0,
        elbow_obstacle(safety.arms[side].elbow).c_str(),
        std::isfinite(safety.base.nearest_clearance) ? safety.base.nearest_clearance : 9.99,
        safety.base.stopped ? 1 : 0,
        tick.commands.arms[side].gripper == core::GripperCommand::closed ? " closed" : "",
        tick.input.hands[side].X_O_C.p.x, tick.input.hands[side].X_O_C.p.y,
        tick.input.hands[side].X_O_C.p.z,
        tick.commands.arms[side].mode == core::ArmMode::active ? " active" : "",
        safety.base.requested.vx, safety.base.requested.vy, safety.base.requested.wz,
        safety.base.commanded.vx, safety.base.commanded.vy, safety.base.commanded.wz,
        base_filter(safety).c_str(), std::acos(std::clamp(axis[2], -1.0, 1.0)),
        std::acos(std::clamp(1.0 - 2.0 * (ee.q.x * ee.q.x + ee.q.y * ee.q.y), -1.0, 1.0)),
        safety.torso.down_blocked ? " down_blocked" : "",
        static_cast<int>(safety.arms[1 - side].end_effector.contact),
        safety.arms[1 - side].end_effector.box);
    if (std::getenv("BODYFOLLOW_TRACE_STAND")) {
      // Where the body is driving: its stand, the detour on the way, the heading faced (W).
      const eval::ParticipantBody& body = loop.participant().body();
      if (body.stand()) {
        std::printf("      stand %5.2f %5.2f %5.2f", (*body.stand())[0], (*body.stand())[1],
                    (*body.stand())[2]);
        if (body.detour()) {
          std::printf(" detour %5.2f %5.2f", (*body.detour())[0], (*body.detour())[1]);
        }
        if (body.heading()) std::printf(" heading %5.2f", *body.heading());
        std::printf("\n");
      }
    }
    if (std::getenv("BODYFOLLOW_TRACE_JOINTS")) {
      // The participant's arm: measured joints, then the targets sent to the port.
      std::printf("      q");
      for (const double q : tick.robot.arms[side].q) std::printf(" %6.3f", q);
      std::printf(" | sent");
      const std::size_t arm_first = side == core::index(core::Side::left)
                                        ? core::port_joint::arm_left_first
                                        : core::port_joint::arm_right_first;
      for (std::size_t j = 0; j < core::kArmJointCount; ++j) {
        std::printf(" %6.3f", tick.sent.joints.position[arm_first + j]);
      }
      const core::ArmSafetyReport& arm = safety.arms[side];
      std::printf(" | hold %d limits pos %x vel %x step %x sing %.2f cond %.0f\n",
                  static_cast<int>(arm.hold), arm.joints.position, arm.joints.velocity,
                  arm.joints.step, arm.singularity.scale, arm.singularity.condition);
    }
  }
  const eval::TrialResult r = loop.finish();
  std::printf("%s %s task %.1f s\n", r.completed ? "completed" : "FAILED", r.failure.c_str(),
              r.task_time_s);
  return 0;
}
