#pragma once
// A controller with a TIAGo++ at its home pose and an operator whose gaze maps to head
// tilt 0 (headset raised by the pitch offset, so eq. 2 stays idle unless a test tilts it),
// stepped at 100 Hz; helpers put an arm's end effector where a test needs it.
#include <Eigen/Geometry>

#include "bodyfollow/core/controller.hpp"
#include "bodyfollow/core/eigen_conversions.hpp"

namespace bodyfollow::core::testing {

// Headset orientation looking at `yaw` (left positive) and `elevation` (up positive), rad.
inline Quat look(double yaw, double elevation) {
  const Eigen::Quaterniond q = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(-elevation, Eigen::Vector3d::UnitY());
  return to_quat(q);
}

// Home-pose grasp frames in base_footprint with the torso at 0.15 (tiago_facts.md, sec. 6).
inline constexpr Vec3 kHomeLeft{0.174, 0.221, 0.691};
inline constexpr Vec3 kHomeRight{0.173, -0.218, 0.691};

inline RobotState home_robot() {
  RobotState robot;
  robot.torso = 0.15;
  for (const Side side : kSides) {
    robot.arms[index(side)].q = ArmConfig{}.home;
    robot.arms[index(side)].X_B_EE.p = side == Side::left ? kHomeLeft : kHomeRight;
  }
  return robot;
}

inline OperatorInput neutral_operator() {
  OperatorInput input;
  input.headset.tracked = true;
  input.headset.R_O_H = look(0.0, HeadConfig{}.pitch_offset);
  for (const Side side : kSides) {
    input.hands[index(side)].tracked = true;
    input.hands[index(side)].X_O_C.p = {0.3, side == Side::left ? 0.2 : -0.2, 1.0};
  }
  return input;
}

inline ControllerConfig with_modes(ChannelModes modes, ControllerConfig config = {}) {
  config.modes = modes;
  return config;
}

class Rig {
 public:
  explicit Rig(const ControllerConfig& config = {}) : controller(config) {}

  Controller controller;
  OperatorInput input = neutral_operator();
  RobotState robot = home_robot();
  Perception perception;
  double t = 0.0;
  double period = 0.01;

  StepResult tick() {
    const StepResult r = controller.step(input, robot, perception, t);
    t += period;
    ++ticks;
    return r;
  }
  int ticks = 0;

  // The first accepted tick only takes the button levels as the reference for edges, so a
  // press helper steps once with nothing pressed first.
  void start() {
    if (ticks == 0) static_cast<void>(tick());
  }

  void look_at(double yaw, double elevation) { input.headset.R_O_H = look(yaw, elevation); }
  // Headset pose that maps to head pan `pan` and tilt `tilt` (inside the clamp range).
  void head_to(double pan, double tilt) { look_at(pan, tilt + HeadConfig{}.pitch_offset); }

  HandController& hand(Side side) { return input.hands[index(side)]; }
  ArmMeasurement& arm(Side side) { return robot.arms[index(side)]; }

  // A press: one tick with the button down, then one with it up; returns the press tick.
  template <class Member>
  StepResult press(Side side, Member button) {
    start();
    hand(side).*button = true;
    const StepResult pressed = tick();
    hand(side).*button = false;
    static_cast<void>(tick());
    return pressed;
  }

  // A touchpad press at (x, y): one tick pressed, then one released; returns the press tick.
  StepResult press_pad(Side side, double x, double y) {
    start();
    hand(side).touchpad = {x, y, true};
    const StepResult pressed = tick();
    hand(side).touchpad = {};
    static_cast<void>(tick());
    return pressed;
  }

  // Activates `side` with its end effector measured at p: the target is p bit for bit on
  // the activation tick (returned), and stays p while the hand does not move. A release
  // tick follows, so the next grip press is an edge again.
  StepResult activate_at(Side side, Vec3 p) {
    start();
    arm(side).X_B_EE.p = p;
    hand(side).grip = true;
    const StepResult r = tick();
    hand(side).grip = false;
    static_cast<void>(tick());
    return r;
  }

  // Moves the hand controller by d (in O) and steps once.
  StepResult move_hand(Side side, Vec3 d) {
    Vec3& p = hand(side).X_O_C.p;
    p = {p.x + d.x, p.y + d.y, p.z + d.z};
    return tick();
  }
};

}  // namespace bodyfollow::core::testing
