// A scripted (non-human) reach-grasp-lift-place of each study object, 20 seeded trials per
// object, judged by the TaskMonitor's events (issue 5: >= 19 of 20). The grasp is physical:
// the fingers squeeze the object through MuJoCo's friction contacts, there is no weld or
// attach constraint. The script reads the object's position from the monitor (as perception
// would), drives the omni base and torso through the RobotPort, and moves the gripper along
// straight Cartesian lines with the project's IK (right/left_grasp chains, torso frame).
// Each trial's seed shifts and turns the object's start pose (±6 mm, ±10°) and the grasp
// point (±4 mm in height, ±3 mm along the approach). The cloth is pinched from above at the
// edge particle nearest the robot (run_cloth; docs/simulation.md, "Cloth: the pinch grasp").
// Environment: BODYFOLLOW_GRASP_TRIALS=N (default 20) and BODYFOLLOW_GRASP_FIRST_TRIAL=K run
// trials K..K+N-1; BODYFOLLOW_GRASP_TRACE=1 prints the gripper and object at each phase.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "bodyfollow/kinematics/ik_solver.hpp"
#include "bodyfollow/kinematics/named_chains.hpp"
#include "bodyfollow/kinematics/robot_model.hpp"
#include "bodyfollow/sim/mujoco_robot.hpp"
#include "bodyfollow/sim/robot_mjcf.hpp"
#include "bodyfollow/sim/scene_description.hpp"
#include "bodyfollow/sim/task_monitor.hpp"
#include "sim_test_support.hpp"

namespace bodyfollow::sim {
namespace {

namespace pj = core::port_joint;
using kinematics::JointVector;
using kinematics::Pose;

constexpr double kControlPeriod = 0.01;   // s
constexpr double kFingerOpen = 0.044;     // m per finger
constexpr double kCartesianSpeed = 0.25;  // m/s along the script's straight lines
constexpr double kApproachSpeed = 0.06;   // m/s
constexpr double kPi = 3.141592653589793;
// Finger pads (URDF): 0.11 m long, from 0.01 m behind to kPadReach beyond the grasping frame.
constexpr double kPadReach = 0.10;  // m
// m: the cloth is as thick as its particles are wide (scene_mjcf.cpp).
const double kClothParticleRadius = object_shape(ObjectKind::cloth).height / 2;
constexpr double kPadTipClearance = 0.002;  // m, pad tips above the table in a pinch
constexpr double kClothSqueeze = 0.006;     // m, finger targets inside a cloth particle

// How one object is carried: where the base and torso stand for the grasp and for the place,
// and where the object's bottom centre is let go.
struct Plan {
  const char* scene;
  std::size_t object;
  core::Side side;
  std::array<double, 3> base_grasp;  // x, y, yaw in odom
  double torso_grasp;                // m
  double grasp_height;               // grasp point above the object's bottom, m
  double lift;                       // m, straight up after closing
  double retract;                    // m, back along the approach after lifting
  std::array<double, 3> base_place;
  double torso_place;
  Vec3 release_bottom;    // object's bottom centre when the fingers open, odom
  double back_off = 0.0;  // m: stop this far short of base_place to raise torso and hand
};

const std::vector<Plan>& plans() {
  // clang-format off
  static const std::vector<Plan> all{
      // Training: high table (front left) to the low table (front right): the base slides.
      {"training", 0, core::Side::left, {0.0, 0.0, 0.0}, 0.25, 0.10, 0.08, 0.10,
       {0.0, -0.75, 0.0}, 0.25, {0.70, -0.45, 0.57}},
      // Collecting: far left on the table, dropped 5 cm above the bin's rim (the hand cannot
      // enter the 0.31 m bin sideways).
      {"collecting", 0, core::Side::left, {0.0, 1.05, 0.0}, 0.25, 0.10, 0.08, 0.10,
       {0.0, -0.3, 0.0}, 0.25, {0.70, 0.0, 0.40}},
      // Organizing: out of the lower shelf, torso up 0.35 m, into the shelf above.
      {"organizing", 0, core::Side::left, {0.0, -0.3, 0.0}, 0.0, 0.10, 0.05, 0.25,
       {0.0, -0.3, 0.0}, 0.35, {0.75, 0.0, 0.87}},
      // Transferring: the base turns 90 degrees left to the basket on the side table.
      {"transferring", 0, core::Side::right, {0.0, 0.4, 0.0}, 0.25, 0.16, 0.10, 0.10,
       {-0.3, 0.15, kPi / 2}, 0.25, {0.0, 0.85, 0.64}},
      // Cleaning: bottle_1 from the high table into the shelf's middle level (the base turns
      // to face the shelf), bottle_2 from the low table into the wall organizer (torso up
      // away from it, then in), bottle_3 from the lowest shelf level onto the high table.
      {"cleaning", 0, core::Side::left, {0.0, -0.1, 0.0}, 0.25, 0.10, 0.08, 0.10,
       {-0.3, -0.4, -kPi / 2}, 0.25, {0.0, -1.1, 0.82}},
      {"cleaning", 1, core::Side::right, {-0.3, 0.3, kPi / 2}, 0.0, 0.10, 0.08, 0.10,
       {-0.45, -0.3, kPi}, 0.35, {-1.15, 0.0, 1.08}, 0.35},
      {"cleaning", 2, core::Side::left, {-0.3, -0.4, -kPi / 2}, 0.0, 0.10, 0.05, 0.25,
       {0.05, -0.5, 0.0}, 0.35, {0.75, -0.2, 0.77}, 0.4},
      // Cloth: pinched from above at the middle of its edge nearest the robot, on the high
      // table; lifted until it hangs clear, carried to the low table (the base turns to face
      // it) and let go with its lower edge just above the table top (run_cloth). Here
      // grasp_height is the pinch point's height above the particle's centre, lift the rise
      // above the table, retract how far the hand comes back towards the robot after the
      // lift, and release_bottom where the pinched edge is let go.
      {"cleaning", 3, core::Side::right, {0.15, -0.1, 0.0}, 0.35, 0.0, 0.30, 0.2,
       {0.1, 0.45, kPi / 2}, 0.35, {0.2, 1.15, 0.78}},
  };
  // clang-format on
  return all;
}

Pose body_pose(const mjModel& m, const mjData& d, const char* name) {
  const int b = mj_name2id(&m, mjOBJ_BODY, name);
  Pose X = Pose::Identity();
  for (int r = 0; r < 3; ++r) {
    X.translation()[r] = d.xpos[3 * b + r];
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = d.xmat[9 * b + 3 * r + c];
  }
  return X;
}

// Grasp frame for a horizontal approach along yaw: x (approach) forward, z (finger width) up,
// y (closing axis) to the left.
Pose grasp_pose(const Eigen::Vector3d& p, double yaw) {
  Pose X = Pose::Identity();
  X.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = p;
  return X;
}

// Grasp frame for a pinch from above: x (approach) straight down, y (closing axis) along
// yaw, so the fingers close across an edge that faces yaw.
Pose pinch_pose(const Eigen::Vector3d& p, double yaw) {
  Pose X = Pose::Identity();
  const double c = std::cos(yaw), s = std::sin(yaw);
  X.linear().col(0) = Eigen::Vector3d(0, 0, -1);
  X.linear().col(1) = Eigen::Vector3d(c, s, 0);
  X.linear().col(2) = Eigen::Vector3d(s, -c, 0);
  X.translation() = p;
  return X;
}

class Script {
 public:
  Script(const std::string& scene, const Plan& plan, std::uint64_t seed)
      : description_(load_scene_description(scene_yaml_path(testing::source_dir(), scene))),
        robot_(scene_mjcf_path(testing::source_dir(), scene), config()),
        monitor_(robot_.model(), description_),
        model_(kinematics::RobotModel::from_urdf_file(robot_urdf_path(testing::source_dir()))),
        ik_(kinematics::named_chain(model_, plan.side, "grasp")),
        plan_(plan),
        rng_(seed) {
    core::JointStates s;
    robot_.read_joint_states(s);
    targets_.position = s.position;
    grippers_.left.finger_position = grippers_.right.finger_position = kFingerOpen;
    arm_first_ = plan.side == core::Side::left ? pj::arm_left_first : pj::arm_right_first;
    perturb_object();
  }

  // Runs the whole script; returns a description of what went wrong ("" on success).
  std::string run() {
    if (description_.objects[plan_.object].kind == ObjectKind::cloth) return run_cloth();
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double dz = 0.004 * u(rng_), dx = 0.003 * u(rng_);
    wait(0.3);  // objects settle

    // Reach: base and torso to the grasp stand, arm to a pre-grasp behind the object.
    set_torso(plan_.torso_grasp);
    drive_base(plan_.base_grasp);
    const double yaw = plan_.base_grasp[2];
    const Eigen::Vector3d approach(std::cos(yaw), std::sin(yaw), 0.0);
    const Eigen::Vector3d bottom = object_bottom();
    // The object's axis sits between the finger pads, 0.05 m beyond the grasping frame.
    const Eigen::Vector3d grasp_point =
        bottom + Eigen::Vector3d(0, 0, plan_.grasp_height + dz) - (0.05 + dx) * approach;
    // From the tucked home pose, first to a point well above the support (a joint-space move
    // may swing the hand low), then straight down to the pre-grasp.
    const Eigen::Vector3d pre_grasp = grasp_point - 0.15 * approach;
    if (!joint_move(grasp_pose(pre_grasp + Eigen::Vector3d(0, 0, 0.15), yaw))) {
      return "ready IK failed";
    }
    trace("ready");
    if (!line_to(grasp_pose(pre_grasp, yaw))) return "pre-grasp IK failed";
    trace("pre-grasp");
    // Slowly between the fingers: the arm servos lag a moving target by about a centimetre
    // at 0.25 m/s, and the open fingers clear a bottle by 12 mm a side.
    if (!line_to(grasp_pose(grasp_point, yaw), kApproachSpeed)) return "approach IK failed";
    trace("approach");
    // Squeeze: a finger target 12 mm inside the object's surface saturates the 16 N limit.
    const double radius = object_shape(description_.objects[plan_.object].kind).radius;
    grip(std::max(0.0, radius - 0.012));
    wait(0.6);
    trace("closed");
    if (!line_to(grasp_pose(grasp_point + Eigen::Vector3d(0, 0, plan_.lift), yaw))) {
      return "lift IK failed";
    }
    if (plan_.retract > 0.0 &&
        !line_to(grasp_pose(
            grasp_point + Eigen::Vector3d(0, 0, plan_.lift) - plan_.retract * approach, yaw))) {
      return "retract IK failed";
    }
    wait(0.2);
    trace("lifted");
    if (!monitor_.grasped(plan_.object)) return "not grasped after the lift";

    // Carry: the base to the place stand, then the torso, with the arm held. With a back-off,
    // the base stops short (clear of the furniture) for the torso and for the hand to rise to
    // the release height, then drives in.
    const double place_yaw = plan_.base_place[2];
    const Eigen::Vector3d place_dir(std::cos(place_yaw), std::sin(place_yaw), 0.0);
    if (plan_.back_off > 0.0) {
      drive_base({plan_.base_place[0] - plan_.back_off * place_dir.x(),
                  plan_.base_place[1] - plan_.back_off * place_dir.y(), place_yaw});
      set_torso(plan_.torso_place);
      drive_base({plan_.base_place[0] - plan_.back_off * place_dir.x(),
                  plan_.base_place[1] - plan_.back_off * place_dir.y(), place_yaw});
      const double rise = plan_.release_bottom[2] + plan_.lift - object_bottom().z();
      if (rise > 0.0 &&
          !line_to(grasp_pose(gripper().translation() + Eigen::Vector3d(0, 0, rise), place_yaw))) {
        return "rise IK failed";
      }
    }
    drive_base(plan_.base_place);
    set_torso(plan_.torso_place);
    drive_base(plan_.base_place);
    trace("carried");
    // Where the grasp frame is relative to the held object now (it may have slipped).
    const Eigen::Vector3d offset = gripper().translation() - object_bottom();
    const Eigen::Vector3d release =
        Eigen::Vector3d(plan_.release_bottom[0], plan_.release_bottom[1], plan_.release_bottom[2]) +
        offset;
    const Eigen::Vector3d above = release + Eigen::Vector3d(0, 0, plan_.lift);
    if (!line_to(grasp_pose(above - plan_.retract * place_dir, place_yaw))) {
      return "pre-place IK failed";
    }
    if (!line_to(grasp_pose(above, place_yaw))) return "place approach IK failed";
    if (!line_to(grasp_pose(release, place_yaw))) return "lowering IK failed";
    trace("lowered");
    grip(kFingerOpen);
    wait(0.6);
    trace("opened");
    // Out slowly while the fingers are beside the object (a lagging hand would drag it).
    if (!line_to(grasp_pose(release - 0.12 * place_dir, place_yaw), kApproachSpeed) ||
        !line_to(grasp_pose(release - 0.2 * place_dir + Eigen::Vector3d(0, 0, 0.02), place_yaw))) {
      return "retreat IK failed";
    }
    wait(1.0);
    trace("end");
    if (!placed_) return "not placed";
    if (!monitor_.placed(plan_.object)) return "placed, then moved out of its target";
    return {};
  }

  // The cloth: a pinch from above. The hand points straight down with its fingers across
  // the cloth's edge; the pad tips stop kPadTipClearance above the table, so the pads
  // squeeze the edge particle (a sphere of kClothParticleRadius) at its equator, the outer
  // pad beside the cloth on the table, the inner one on the cloth. Lifted, the cloth hangs
  // from the pinched edge; carried over the target table, it is let go with its lower edge
  // a few centimetres above the top and falls flat-ish onto it.
  std::string run_cloth() {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double dz = 0.002 * u(rng_), dx = 0.003 * u(rng_);
    wait(0.3);
    set_torso(plan_.torso_grasp);
    drive_base(plan_.base_grasp);
    const double yaw = plan_.base_grasp[2];
    const Eigen::Vector3d toward_robot(-std::cos(yaw), -std::sin(yaw), 0.0);
    const int particle = nearest_particle(cloth_center() + 0.12 * toward_robot);
    const Eigen::Vector3d p = particle_position(particle);
    // The pads reach kPadReach beyond the grasping frame; the frame stands that far above
    // the tips, which stop kPadTipClearance above the table under the particle.
    const double tip_z = p.z() - kClothParticleRadius + kPadTipClearance + dz;
    const Eigen::Vector3d pinch(p.x() + dx * toward_robot.x(), p.y() + dx * toward_robot.y(),
                                tip_z + kPadReach + plan_.grasp_height);
    if (!joint_move(pinch_pose(pinch + Eigen::Vector3d(0, 0, 0.1), yaw))) {
      return "ready IK failed";
    }
    trace("ready");
    if (!line_to(pinch_pose(pinch, yaw), kApproachSpeed)) return "approach IK failed";
    trace("approach");
    // Finger targets 3 mm inside the particle's surface: the servo (kp 2408 N/m) squeezes
    // with about 7 N, plenty for a 0.05 kg cloth, and the pads do not crush the particle.
    grip(kClothParticleRadius - kClothSqueeze);
    wait(1.2);  // the fingers close at 0.05 m/s: 0.044 m takes 0.9 s
    trace("closed");
    trace_particle(particle);
    const Eigen::Vector3d lifted = pinch + Eigen::Vector3d(0, 0, plan_.lift);
    // Off the table by 2 cm first (the other particles still rest on it), then up.
    if (!line_to(pinch_pose(pinch + Eigen::Vector3d(0, 0, 0.02), yaw), kApproachSpeed) ||
        !line_to(pinch_pose(lifted, yaw), kApproachSpeed)) {
      return "lift IK failed";
    }
    trace("up");
    trace_particle(particle);
    if (!line_to(pinch_pose(lifted + plan_.retract * toward_robot, yaw))) {
      return "retract IK failed";
    }
    wait(0.5);
    trace("lifted");
    if (!monitor_.grasped(plan_.object)) return "not grasped after the lift";

    drive_base(plan_.base_place);
    set_torso(plan_.torso_place);
    drive_base(plan_.base_place);
    wait(0.5);  // the hanging cloth stops swinging
    trace("carried");
    const double place_yaw = plan_.base_place[2];
    const Eigen::Vector3d release(plan_.release_bottom[0], plan_.release_bottom[1],
                                  plan_.release_bottom[2] + kPadReach + plan_.grasp_height);
    if (!line_to(pinch_pose(release, place_yaw))) return "place IK failed";
    wait(0.5);
    trace("lowered");
    grip(kFingerOpen);
    wait(0.6);
    trace("opened");
    if (!line_to(pinch_pose(release + Eigen::Vector3d(0, 0, 0.1), place_yaw), kApproachSpeed)) {
      return "retreat IK failed";
    }
    wait(1.5);
    trace("end");
    if (!placed_) return "not placed";
    if (!monitor_.placed(plan_.object)) return "placed, then moved out of its target";
    return {};
  }

  // BODYFOLLOW_GRASP_TRACE=1 prints where the gripper and the object are at each phase.
  void trace(const char* phase) const {
    if (std::getenv("BODYFOLLOW_GRASP_TRACE") == nullptr) return;
    const Eigen::Vector3d g = gripper().translation();
    const Eigen::Vector3d b = object_bottom();
    core::JointStates s;
    robot_.read_joint_states(s);
    const std::size_t f =
        plan_.side == core::Side::left ? pj::gripper_left_first : pj::gripper_right_first;
    std::printf(
        "    %-10s t %.2f grip %.3f %.3f %.3f obj %.3f %.3f %.3f fingers %.4f %.4f ncon %d\n",
        phase, robot_.time(), g.x(), g.y(), g.z(), b.x(), b.y(), b.z(), s.position[f],
        s.position[f + 1], robot_.data().ncon);
  }

  // With BODYFOLLOW_GRASP_TRACE: the pinched particle and its contacts with the fingers.
  void trace_particle(int body) const {
    if (std::getenv("BODYFOLLOW_GRASP_TRACE") == nullptr) return;
    const Eigen::Vector3d p = particle_position(body);
    std::printf("    particle %.4f %.4f %.4f\n", p.x(), p.y(), p.z());
    const mjModel& m = robot_.model();
    const mjData& d = robot_.data();
    for (int c = 0; c < d.ncon; ++c) {
      const mjContact& k = d.contact[c];
      const int other = m.geom_bodyid[k.geom1] == body   ? k.geom2
                        : m.geom_bodyid[k.geom2] == body ? k.geom1
                                                         : -1;
      if (other < 0) continue;
      const char* name = mj_id2name(&m, mjOBJ_BODY, m.geom_bodyid[other]);
      std::printf("    contact with %s at %.4f %.4f %.4f, normal %.2f %.2f %.2f, depth %.4f\n",
                  name != nullptr ? name : "?", k.pos[0], k.pos[1], k.pos[2], k.frame[0],
                  k.frame[1], k.frame[2], -k.dist);
    }
  }
  [[nodiscard]] bool grasped_seen() const { return grasped_; }
  [[nodiscard]] bool released_seen() const { return released_; }
  [[nodiscard]] bool complete_seen() const { return complete_; }
  [[nodiscard]] Eigen::Vector3d cloth_center() const {
    const Vec3& c = monitor_.object_positions()[plan_.object];
    return {c[0], c[1], c[2]};
  }
  // The cloth's particle bodies (<name>_B<i>_<j>), as the monitor averages them.
  [[nodiscard]] std::vector<int> particles() const {
    std::vector<int> ids;
    const std::string prefix = description_.objects[plan_.object].name + "_B";
    for (int b = 0; b < robot_.model().nbody; ++b) {
      const char* n = mj_id2name(&robot_.model(), mjOBJ_BODY, b);
      if (n != nullptr && std::string(n).rfind(prefix, 0) == 0) ids.push_back(b);
    }
    return ids;
  }
  [[nodiscard]] Eigen::Vector3d particle_position(int body) const {
    const mjtNum* x = robot_.data().xpos + 3 * body;
    return {x[0], x[1], x[2]};
  }
  [[nodiscard]] int nearest_particle(const Eigen::Vector3d& p) const {
    int best = -1;
    double best_d = 1e9;
    for (int b : particles()) {
      const double d = (particle_position(b) - p).norm();
      if (d < best_d) best_d = d, best = b;
    }
    return best;
  }
  [[nodiscard]] Eigen::Vector3d object_bottom() const {
    const Vec3& c = monitor_.object_positions()[plan_.object];
    const double h = object_shape(description_.objects[plan_.object].kind).height / 2;
    return {c[0], c[1], c[2] - h};
  }

 private:
  static SimConfig config() {
    SimConfig c;
    c.lasers.enabled = false;
    return c;
  }

  void perturb_object() {
    const SceneObject& o = description_.objects[plan_.object];
    // The cloth's free joint is on its centre particle body (scene_mjcf.cpp).
    const std::string name = o.kind == ObjectKind::cloth ? o.name + "_B1_1" : o.name;
    const int body = mj_name2id(&robot_.model(), mjOBJ_BODY, name.c_str());
    if (body < 0) return;
    const int joint = robot_.model().body_jntadr[body];
    if (joint < 0) return;
    mjData& d = robot_.mutable_data();
    const int q = robot_.model().jnt_qposadr[joint];
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    d.qpos[q] += 0.006 * u(rng_);
    d.qpos[q + 1] += 0.006 * u(rng_);
    const double a = 10.0 * kPi / 180.0 * u(rng_);
    const Eigen::Quaterniond turn(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()));
    d.qpos[q + 3] = turn.w();
    d.qpos[q + 4] = turn.x();
    d.qpos[q + 5] = turn.y();
    d.qpos[q + 6] = turn.z();
    mj_forward(&robot_.model(), &d);
  }

  void tick() {
    robot_.send_joint_targets(targets_);
    robot_.send_gripper_targets(grippers_);
    robot_.advance(kControlPeriod);
    monitor_.update(robot_.data(), robot_.time());
    for (const TaskEvent& e : monitor_.events()) {
      if (e.object >= 0 && static_cast<std::size_t>(e.object) != plan_.object) continue;
      grasped_ = grasped_ || e.kind == TaskEventKind::grasped;
      released_ = released_ || e.kind == TaskEventKind::released;
      placed_ = placed_ || e.kind == TaskEventKind::placed;
      complete_ = complete_ || e.kind == TaskEventKind::task_complete;
    }
  }

  void wait(double seconds) {
    for (int i = 0; i < static_cast<int>(seconds / kControlPeriod + 0.5); ++i) tick();
  }

  void grip(double opening) {
    core::GripperTarget& g = plan_.side == core::Side::left ? grippers_.left : grippers_.right;
    g.finger_position = opening;
    g.max_force = 16.0;
  }

  void set_torso(double height) { targets_.position[pj::torso] = height; }

  // Drives the base to (x, y, yaw) in odom with a proportional law on the odometry, and waits
  // for the torso too.
  void drive_base(const std::array<double, 3>& goal) {
    core::BaseOdometryState odom;
    for (int i = 0; i < 1000; ++i) {
      robot_.read_odometry(odom);
      const double ex = goal[0] - odom.x, ey = goal[1] - odom.y;
      const double eyaw = std::remainder(goal[2] - odom.yaw, 2 * kPi);
      core::JointStates s;
      robot_.read_joint_states(s);
      const bool torso_there =
          std::abs(s.position[pj::torso] - targets_.position[pj::torso]) < 5e-3;
      if (std::hypot(ex, ey) < 5e-3 && std::abs(eyaw) < 5e-3 && torso_there) break;
      const double c = std::cos(odom.yaw), sn = std::sin(odom.yaw);
      core::BaseTwistCommand twist;
      twist.vx = std::clamp(1.5 * (c * ex + sn * ey), -0.5, 0.5);
      twist.vy = std::clamp(1.5 * (-sn * ex + c * ey), -0.5, 0.5);
      twist.wz = std::clamp(2.0 * eyaw, -1.0, 1.0);
      robot_.send_base_twist(twist);
      tick();
    }
    robot_.send_base_twist({});
    wait(0.3);
  }

  [[nodiscard]] Pose torso() const {
    return body_pose(robot_.model(), robot_.data(), "torso_lift_link");
  }
  [[nodiscard]] Pose gripper() const {
    return body_pose(robot_.model(), robot_.data(),
                     plan_.side == core::Side::left ? "gripper_left_grasping_frame"
                                                    : "gripper_right_grasping_frame");
  }
  [[nodiscard]] JointVector arm_targets() const {
    JointVector q(7);
    for (std::size_t k = 0; k < 7; ++k)
      q[static_cast<Eigen::Index>(k)] = targets_.position[arm_first_ + k];
    return q;
  }
  void set_arm(const JointVector& q) {
    for (std::size_t k = 0; k < 7; ++k)
      targets_.position[arm_first_ + k] = q[static_cast<Eigen::Index>(k)];
  }

  std::optional<JointVector> solve(const Pose& X_WG, const JointVector& seed) {
    const Pose X_TG = torso().inverse() * X_WG;
    const kinematics::IkResult r = ik_.solve(X_TG, seed);
    if (!r.solved() && (r.position_error > 2e-3 || r.orientation_error > 0.02)) {
      if (std::getenv("BODYFOLLOW_GRASP_TRACE") != nullptr) {
        std::printf("      IK %s: %.4f m %.4f rad\n", std::string(to_string(r.status)).c_str(),
                    r.position_error, r.orientation_error);
      }
      return std::nullopt;
    }
    return r.q;
  }

  // Waits until the arm's measured joints are at their targets.
  void settle_arm(double max_seconds = 1.0) {
    for (int i = 0; i < static_cast<int>(max_seconds / kControlPeriod); ++i) {
      core::JointStates s;
      robot_.read_joint_states(s);
      double worst = 0.0;
      for (std::size_t k = 0; k < 7; ++k) {
        worst = std::max(worst,
                         std::abs(s.position[arm_first_ + k] - targets_.position[arm_first_ + k]));
      }
      if (worst < 5e-3) return;
      tick();
    }
  }

  bool joint_move(const Pose& X_WG) {
    const auto q = solve(X_WG, arm_targets());
    if (!q) return false;
    set_arm(*q);
    settle_arm(4.0);
    return true;
  }

  // Straight line from the current gripper pose to X_WG at kCartesianSpeed.
  bool line_to(const Pose& X_WG, double speed = kCartesianSpeed) {
    const Pose from = gripper();
    const Eigen::Vector3d delta = X_WG.translation() - from.translation();
    const int steps = std::max(1, static_cast<int>(delta.norm() / (speed * kControlPeriod)));
    const Eigen::Quaterniond q0(from.linear()), q1(X_WG.linear());
    for (int i = 1; i <= steps; ++i) {
      const double s = static_cast<double>(i) / steps;
      Pose X = Pose::Identity();
      X.linear() = q0.slerp(s, q1).toRotationMatrix();
      X.translation() = from.translation() + s * delta;
      // Tracking steps: the nearest solution, within the joints' speed limits, no jumps.
      const kinematics::IkResult r =
          ik_.track(torso().inverse() * X, arm_targets(), kControlPeriod);
      if (r.status == kinematics::IkStatus::invalid_input ||
          r.status == kinematics::IkStatus::jump_rejected) {
        return false;
      }
      set_arm(r.q);
      tick();
    }
    // The end pose exactly (tracking may lag by a step).
    for (int k = 0; k < 50; ++k) {
      const kinematics::IkResult r =
          ik_.track(torso().inverse() * X_WG, arm_targets(), kControlPeriod);
      set_arm(r.q);
      tick();
      if (r.solved()) break;
    }
    settle_arm();
    return true;
  }

  SceneDescription description_;
  MujocoRobot robot_;
  TaskMonitor monitor_;
  kinematics::RobotModel model_;
  kinematics::IkSolver ik_;
  Plan plan_;
  std::mt19937_64 rng_;
  core::JointTargets targets_;
  core::GripperTargets grippers_;
  std::size_t arm_first_ = 0;
  bool grasped_ = false, released_ = false, placed_ = false, complete_ = false;
};

int trials() {
  const char* env = std::getenv("BODYFOLLOW_GRASP_TRIALS");
  return env != nullptr ? std::max(1, std::atoi(env)) : 20;
}

class ScriptedGrasp : public ::testing::TestWithParam<Plan> {};

TEST_P(ScriptedGrasp, SucceedsInAtLeast19Of20SeededTrials) {
  const Plan& plan = GetParam();
  const int n = trials();
  int ok = 0;
  const char* first_env = std::getenv("BODYFOLLOW_GRASP_FIRST_TRIAL");
  const int first = first_env != nullptr ? std::atoi(first_env) : 0;
  for (int trial = first; trial < first + n; ++trial) {
    Script script(plan.scene, plan, 1000 + static_cast<std::uint64_t>(trial));
    const std::string failure = script.run();
    const bool success = failure.empty() && script.grasped_seen() && script.released_seen();
    if (success) {
      ++ok;
    } else {
      const Eigen::Vector3d b = script.object_bottom();
      std::printf(
          "  %s object %zu trial %d: %s (grasped %d, released %d; object at %.3f %.3f %.3f)\n",
          plan.scene, plan.object, trial, failure.empty() ? "events missing" : failure.c_str(),
          script.grasped_seen(), script.released_seen(), b.x(), b.y(), b.z());
    }
  }
  std::printf("  %s object %zu: %d/%d placed\n", plan.scene, plan.object, ok, n);
  EXPECT_GE(ok * 20, 19 * n) << ok << " of " << n << " trials succeeded";
}

INSTANTIATE_TEST_SUITE_P(StudyObjects, ScriptedGrasp, ::testing::ValuesIn(plans()),
                         [](const ::testing::TestParamInfo<Plan>& p) {
                           return std::string(p.param.scene) + "_" + std::to_string(p.param.object);
                         });

}  // namespace
}  // namespace bodyfollow::sim
