#pragma once
// A safety layer and a controller stepped together the way the session loop does (gate ->
// Controller::step -> filter -> IK -> limit), in a scene the test builds: furniture boxes, an
// optional fast region, laser points. The IK is not linked into core's tests, so stage 3 gets
// the joint proposal the test sets (`proposal`); everything else is the real code.
#include <vector>

#include "bodyfollow/core/safety_layer.hpp"
#include "controller_rig.hpp"

namespace bodyfollow::core::testing {

// Elbow (arm_4_link) positions at the home pose, roughly (tiago_facts.md; only their
// distance to the test's obstacles matters).
inline constexpr Vec3 kElbowLeft{-0.05, 0.35, 0.75};
inline constexpr Vec3 kElbowRight{-0.05, -0.35, 0.75};

inline PortJointArray home_joints() {
  PortJointArray q{};
  q[port_joint::torso] = 0.15;
  for (std::size_t k = 0; k < kArmJointCount; ++k) {
    q[port_joint::arm_left_first + k] = ArmConfig{}.home[k];
    q[port_joint::arm_right_first + k] = ArmConfig{}.home[k];
  }
  return q;
}

class SafetyRig : public Rig {
 public:
  explicit SafetyRig(const ControllerConfig& controller_config = {},
                     const SafetyConfig& safety_config = {})
      : Rig(controller_config), safety(safety_config) {
    world.arms[0] = {kElbowLeft, kHomeLeft, 5.0};
    world.arms[1] = {kElbowRight, kHomeRight, 5.0};
    world.joint_positions = home_joints();
    proposal.targets.position = home_joints();
    proposal.condition_at_target = {5.0, 5.0};
  }

  SafetyLayer safety;
  SafetyWorld world;
  std::vector<SafetyBox> furniture;
  std::vector<PlanarPoint> laser;
  InputTiming timing{true, 0.0, 0.0};
  JointProposal proposal;
  bool input_arrives = true;  // false: the operator input stops arriving (timing ages)

  struct Tick {
    SafetyReport report;
    GateResult gated;
    StepResult controller;
    Commands commands;  // after filter()
    LimitResult joints;
  };

  // One full tick at time t (monotonic): a fresh input arrives now unless input_arrives is
  // false. The robot's measured end effectors are set from world.arms (one source of truth).
  Tick step() {
    world.furniture = furniture;
    world.laser_points_B = laser;
    timing.now = t;
    if (input_arrives) {
      timing.received = true;
      timing.last_arrival = t;
    }
    for (const Side side : kSides)
      robot.arms[index(side)].X_B_EE.p = world.arms[index(side)].p_B_EE;
    Tick k;
    k.gated = safety.gate(world, input, timing, k.report);
    k.controller = controller.step(k.gated.input, robot, k.gated.perception, t);
    k.commands = safety.filter(world, k.controller.commands, k.report);
    proposal.dt = period;
    k.joints = safety.limit(world, proposal, k.report);
    t += period;
    ++ticks;
    return k;
  }

  // Presses grip on `side` (one tick down, one up) so the arm becomes active.
  void activate(Side side) {
    static_cast<void>(step());
    hand(side).grip = true;
    static_cast<void>(step());
    hand(side).grip = false;
    static_cast<void>(step());
  }
};

}  // namespace bodyfollow::core::testing
