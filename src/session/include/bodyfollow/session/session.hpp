#pragma once
// One control tick end to end (DESIGN.md, "The data flow"): read the robot through its
// RobotPort, run the controller step, solve each active arm's IK, send the commands, and let
// one control period pass. The same loop drives the simulator, a real robot's port, the
// demo and the study runner; what it did each tick is kept in a SessionTick for logs,
// display and metrics.
//
// Real time: construction allocates; tick() allocates nothing, throws nothing and reads no
// clock (the port's robot time is the controller's time).
#include <array>

#include "bodyfollow/config/app_config.hpp"
#include "bodyfollow/core/controller.hpp"
#include "bodyfollow/core/robot_port.hpp"
#include "bodyfollow/core/safety_layer.hpp"
#include "bodyfollow/kinematics/ik_result.hpp"
#include "bodyfollow/kinematics/robot_model.hpp"
#include "bodyfollow/session/arm_ik.hpp"
#include "bodyfollow/session/port_commands.hpp"
#include "bodyfollow/session/robot_reader.hpp"

namespace bodyfollow::session {

struct ArmIkReport {
  bool solved_this_tick = false;  // the arm was active and IK ran
  kinematics::IkStatus status = kinematics::IkStatus::invalid_input;
  int iterations = 0;
  double position_error = 0.0;     // m, of the joints sent
  double orientation_error = 0.0;  // rad
};

struct SessionTick {
  double t = 0.0;             // robot time at the start of the tick (the controller's t)
  core::OperatorInput input;  // as the controller saw it (after the safety gate when applied)
  core::RobotState robot;
  core::Perception perception;
  core::StepResult step;        // the controller's output (before the safety layer)
  bool safety_applied = false;  // this tick ran the safety layer's three stages
  core::Commands commands;      // what went to the IK and the base (after filter())
  core::SafetyReport safety;    // the safety layer's record (when applied)
  std::array<ArmIkReport, core::kSideCount> ik{};
  PortCommands sent;
};

class Session {
 public:
  // Throws std::invalid_argument for an invalid controller or IK configuration.
  Session(const config::AppConfig& config, const kinematics::RobotModel& model,
          core::RobotPort& port);

  // The robot as the port reports it now (what an operator looking at it would see). The
  // next tick() reuses this reading instead of reading the port and running FK again, so
  // observing before building the input costs nothing extra.
  [[nodiscard]] const core::RobotState& observe();

  // One guarded control tick (docs/safety.md, "In the session loop"): the safety layer's
  // gate() before the controller, filter() between the controller and the IK, limit() after
  // the IK. `world` describes the robot's surroundings now (sim::SafetyWorldBuilder in
  // simulation); `timing` says when the operator input last arrived, on a monotonic clock
  // (its arrival time, never the message's own stamp).
  const SessionTick& tick(const core::OperatorInput& input, const core::SafetyWorld& world,
                          const core::InputTiming& timing);

  // One control tick WITHOUT the safety layer, with a given perception summary: for replays
  // of recorded sessions and the scenario tests' unguarded control cases.
  const SessionTick& tick(const core::OperatorInput& input, const core::Perception& perception);

  [[nodiscard]] double period() const { return period_; }
  [[nodiscard]] double time() const { return port_.time(); }
  [[nodiscard]] core::Controller& controller() { return controller_; }
  [[nodiscard]] const SessionTick& last() const { return last_; }
  [[nodiscard]] const RobotReader& reader() const { return reader_; }
  [[nodiscard]] core::SafetyLayer& safety() { return safety_; }

 private:
  void begin_tick(const core::OperatorInput& input);
  void update_arm_targets(const core::Commands& commands, double dt);
  void send_and_advance();

  core::RobotPort& port_;
  double period_;
  core::Controller controller_;
  core::SafetyLayer safety_;
  RobotReader reader_;
  std::array<ArmIk, core::kSideCount> ik_;
  core::ArmJoints arm_velocity_;  // rad/s: safety.joints.arm_velocity
  double home_speed_;             // homing's pace: this fraction of arm_velocity_
  core::JointStates joints_;
  core::BaseOdometryState odometry_;
  core::RobotState observed_;
  bool observed_since_advance_ = false;  // observed_ and joints_ are what the port reports now
  ArmTargets arm_targets_;
  std::array<bool, core::kSideCount> was_active_{};
  bool targets_initialised_ = false;
  SessionTick last_;
};

}  // namespace bodyfollow::session
