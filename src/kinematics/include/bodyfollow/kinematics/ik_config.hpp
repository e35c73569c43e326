#pragma once
// Configuration of the arm IK solver (IkSolver): one-shot search and teleoperation tracking.
// Follows core/config_schema.hpp: describe() lists every field with unit, bounds and doc.
#include <array>
#include <cstdint>
#include <string_view>

namespace bodyfollow::kinematics {

// Which solution a one-shot solve returns (TRAC-IK's solve types).
enum class IkSolveType : std::uint8_t {
  speed = 0,           // the first solution found
  distance = 1,        // of all found within the budget, the closest to the seed
  manipulability = 2,  // of all found within the budget, the largest σ_min/σ_max of J
};
inline constexpr std::array<std::string_view, 3> kIkSolveTypeNames{"speed", "distance",
                                                                   "manipulability"};

// How a one-shot solve searches after the attempt from the seed fails.
enum class IkStrategy : std::uint8_t {
  interleaved = 0,  // damped least squares restarts, every k-th restart an SQP run instead
  dls_only = 1,     // damped least squares restarts only
  slsqp_only = 2,   // SQP runs only (ik_sqp.hpp: SLSQP's method on the bounds, our own code)
};
inline constexpr std::array<std::string_view, 3> kIkStrategyNames{"interleaved", "dls_only",
                                                                  "slsqp_only"};

// Teleoperation tracking (IkSolver::track): seeded from the current joints, never a jump.
struct IkTeleopConfig {
  double velocity_scale = 1.0;
  double max_joint_jump = 1.0471975511965976;  // π/3
  double limit_margin = 0.1;
  double prismatic_limit_margin = 0.02;
  double margin_yield = 0.7;
  double posture_gain = 0.8;
  int lookahead_steps = 30;
  double elbow_straight_band = 0.2;
  int max_iterations = 60;
  double timeout = 0.001;

  template <class V>
  void describe(V& v) {
    v.number("velocity_scale", velocity_scale, "", 0.01, 1.0,
             "Per-step joint change is at most velocity_scale x the URDF velocity limit x dt "
             "(1: the joint's own limit).");
    v.number("max_joint_jump", max_joint_jump, "rad", 0.001, 3.1416,
             "A tracking solution whose joint-space change (Euclidean norm) exceeds this is "
             "rejected and the current joints are held (public baseline: pi/3).");
    v.number("limit_margin", limit_margin, "rad", 0.0, 0.5,
             "Tracking keeps revolute joints this far inside their limits (MoveIt Servo's "
             "default joint limit margin, 0.1 rad).");
    v.number("prismatic_limit_margin", prismatic_limit_margin, "m", 0.0, 0.1,
             "Tracking keeps prismatic joints (torso lift) this far inside their limits "
             "(TIAGo's torso_eps, 0.02 m).");
    v.number("margin_yield", margin_yield, "", 0.0, 1.0,
             "Soft margins: when a tracking step cannot reach its target outside the limit "
             "margins, it may use this fraction of them (1: up to the limits themselves, "
             "never past them); 0 keeps the margins hard.");
    v.number("posture_gain", posture_gain, "", 0.0, 1.0,
             "While the target moves, the joints drift toward mid-range in the null space of "
             "the pose, by this fraction of one step's motion at a limit (0 at mid-range): it "
             "keeps the arm away from limits and from postures that cannot follow; 0 "
             "disables it.");
    v.integer("lookahead_steps", lookahead_steps, 0, 1000,
              "Look-ahead on the operator's motion: the target's velocity over the last step, "
              "extrapolated this many steps; when that predicted target would be out of reach "
              "at the velocity limits, the self-motion of this step heads for where it can be "
              "reached. 0 disables it.");
    v.number("elbow_straight_band", elbow_straight_band, "rad", 0.0, 1.0,
             "The elbow (a chain joint named *_4_joint, TIAGo's arm_{side}_4_joint) is near the "
             "straight arm below this angle; there a tracking step that would bend it further "
             "toward its lower limit takes instead a solution within the step that does not, "
             "if there is one: the elbow keeps to the side of the straight arm with the room "
             "to follow. 0 disables it.");
    v.integer("max_iterations", max_iterations, 1, 10000,
              "Iteration budget of one tracking step (forward kinematics + Jacobian "
              "evaluations); from the previous solution a reachable target takes 2-4.");
    v.number("timeout", timeout, "s", 0.00001, 0.1,
             "Wall-clock bound of one tracking step, when the caller supplies a clock.");
  }
};

struct IkConfig {
  IkSolveType solve_type = IkSolveType::speed;
  IkStrategy strategy = IkStrategy::interleaved;
  double tolerance = 1e-5;
  double orientation_weight = 0.2;
  double timeout = 0.005;
  int max_iterations = 5000;
  int iterations_per_attempt = 40;
  int dls_attempts_per_slsqp = 32;
  int slsqp_evaluations = 60;
  int seed = 1;
  IkTeleopConfig teleop;

  template <class V>
  void describe(V& v) {
    v.choice("solve_type", solve_type, kIkSolveTypeNames,
             "Which solution a one-shot solve returns: the first found (speed), or, searching "
             "the whole budget, the closest to the seed (distance) or the best conditioned "
             "(manipulability). TRAC-IK's default: speed.");
    v.choice("strategy", strategy, kIkStrategyNames,
             "One-shot search: damped least squares with random restarts, interleaved with "
             "runs of a bound-constrained SQP (interleaved), or either alone.");
    v.number("tolerance", tolerance, "m or rad", 1e-9, 1e-2,
             "A pose is reached when both the position error norm (m) and the rotation "
             "error angle (rad) are at most this (TRAC-IK's default eps 1e-5, there per "
             "component).");
    v.number("orientation_weight", orientation_weight, "m/rad", 0.01, 10.0,
             "Metres of position error one radian of orientation error counts as, when a "
             "target cannot be reached exactly (closest feasible configuration) and in the "
             "search's steps.");
    v.number("timeout", timeout, "s", 0.00001, 10.0,
             "Wall-clock budget of a one-shot solve when the caller supplies a clock (TRAC-IK "
             "default 5 ms).");
    v.integer("max_iterations", max_iterations, 1, 100000000,
              "Iteration budget of a one-shot solve (forward kinematics + Jacobian "
              "evaluations; about 1 us each, so the default is about the timeout): with it "
              "alone, results are reproducible bit for bit.");
    v.integer("iterations_per_attempt", iterations_per_attempt, 2, 10000,
              "A damped least squares attempt that has not converged after this many "
              "iterations is abandoned for a random restart.");
    v.integer("dls_attempts_per_slsqp", dls_attempts_per_slsqp, 1, 1000,
              "Interleaved strategy: after this many failed damped least squares attempts, "
              "one SQP run from a random start.");
    v.integer("slsqp_evaluations", slsqp_evaluations, 2, 100000,
              "Evaluations (forward kinematics + Jacobian) of one SQP run.");
    v.integer("seed", seed, 0, 2147483647,
              "Seed of the solver's own random restarts; every solve starts from it, so the "
              "same inputs give the same output.");
    v.section("teleop", teleop, "Teleoperation tracking (IkSolver::track).");
  }
};

}  // namespace bodyfollow::kinematics
