#pragma once
// Arm inverse kinematics on the project's own FK and Jacobian (docs/ik.md).
//
// One solver per chain (per arm). Two entry points:
//  - solve(): a one-shot solve from a seed, searching the whole joint box with random
//    restarts of damped least squares interleaved with SQP runs, and returning a solution
//    by solve type (speed / distance / manipulability), TRAC-IK's interface.
//  - track(): one teleoperation step from the current joints: toward the nearest solution
//    (damped least squares from the current joints, least-norm in units of each joint's
//    speed limit, inside the limits less a margin), no joint faster than its velocity limit
//    (all slowed alike when one would be), never a jump; an unreachable target gives the
//    closest such configuration and a status saying so.
//
// Deterministic: the same inputs, configuration and seed give bitwise-identical results (the
// restarts come from the solver's own generator, reseeded on every solve; only a wall-clock
// budget makes results depend on the machine). No allocation after construction, in any
// strategy or in track() (tests/kinematics/ik_malloc_test.cpp counts C mallocs too).
// Instances share nothing: two solvers may run on two threads; one solver is one thread's.
#include "bodyfollow/kinematics/chain.hpp"
#include "bodyfollow/kinematics/ik_box.hpp"
#include "bodyfollow/kinematics/ik_config.hpp"
#include "bodyfollow/kinematics/ik_dls.hpp"
#include "bodyfollow/kinematics/ik_random.hpp"
#include "bodyfollow/kinematics/ik_result.hpp"
#include "bodyfollow/kinematics/ik_sqp.hpp"
#include "bodyfollow/kinematics/ik_target_history.hpp"

namespace bodyfollow::kinematics {

class IkSolver {
 public:
  // Throws std::invalid_argument if the configuration is out of bounds (with every problem)
  // or the chain has no joints.
  explicit IkSolver(Chain chain, const IkConfig& config = {});

  // Joints reaching X_RG (goal pose of the tip in the chain's root frame) from `seed`.
  // q is always within the joint limits; status solved or not_found (q = the closest found).
  [[nodiscard]] IkResult solve(const Pose& X_RG, const JointVector& seed, const IkBudget& budget);
  // The budget of config().timeout / max_iterations, with the caller's clock (or none).
  [[nodiscard]] IkResult solve(const Pose& X_RG, const JointVector& seed, IkClock clock = {});

  // One tracking step of dt seconds from the current joints q_current.
  [[nodiscard]] IkResult track(const Pose& X_RG, const JointVector& q_current, double dt,
                               const IkBudget& budget);
  [[nodiscard]] IkResult track(const Pose& X_RG, const JointVector& q_current, double dt,
                               IkClock clock = {});

  [[nodiscard]] const Chain& chain() const { return chain_; }
  [[nodiscard]] const IkConfig& config() const { return config_; }
  // The box of one-shot solves: the joint limits (continuous joints: ±∞).
  [[nodiscard]] const IkBox& limits_box() const { return limits_; }
  // Where a tracking step from q_current may go: the limits less their margins (a joint
  // already inside a margin may stay or move inward) ∩ one step of dt at the velocity limit.
  // False when q_current is more than one step outside its limits (nothing is safe).
  [[nodiscard]] bool tracking_box(const JointVector& q_current, double dt, IkBox& box) const;

 private:
  void random_configuration(JointVector& q);
  // After a run of dls_ ending at q: does the one-step bound (not a limit) hold a joint back?
  [[nodiscard]] bool held_by_step(const JointVector& q, const IkBox& step_box,
                                  const JointVector& start) const;
  void finish(IkResult& result, const PoseError& error) const;
  [[nodiscard]] IkResult track_step(const Pose& X_RG, const JointVector& q_current, double dt,
                                    IkBudgetTracker& tracker, const Pose* X_future);
  // Look-ahead: if the predicted target X_future is out of reach from q (a solution of X_RG)
  // within the look-ahead's time, replaces q by a solution of X_RG within step_box whose
  // self-motion heads for where X_future can be reached from start; true if it did.
  bool steer_toward(const Pose& X_RG, const Pose& X_future, const JointVector& start,
                    const IkBox& step_box, double dt, int iterations, IkBudgetTracker& tracker,
                    JointVector& q, PoseError& error);
  // The straight elbow: if q (this step's answer) bends the elbow below the band and lower
  // than start, replaces it by a solution of X_RG within step_box whose elbow does not go
  // lower, if there is one (result then solved).
  void keep_elbow_bent(const Pose& X_RG, const JointVector& start, const IkBox& step_box,
                       IkBudgetTracker& tracker, JointVector& q, IkResult& result);
  // The weighted error left toward X_future after a run from q inside the tracking box of
  // `horizon` seconds (0: reached; ∞: no budget).
  double future_miss(const JointVector& q, const Pose& X_future, double horizon, int iterations,
                     IkBudgetTracker& tracker);

  Chain chain_;
  IkConfig config_;
  IkBox limits_;
  JointVector sample_lower_, sample_upper_;  // restart range (finite)
  JointVector margin_;                       // tracking margin per joint
  JointVector max_speed_;                    // velocity limit × scale per joint (∞: none)
  JointVector speed_scale_;                  // velocity limit per joint (1 where none)
  IkDls dls_;
  IkSqp sqp_;
  IkRandom random_;
  int elbow_ = -1;                  // the elbow joint's index (-1: the chain has none)
  IkTargetHistory history_;         // the tracking stream's recent targets (look-ahead)
  double margin_fraction_ = 1.0;    // of margin_ that tracking_box keeps (soft margins: less)
  bool nearest_converged_ = false;  // the last track_step found a solution (maybe far)
};

}  // namespace bodyfollow::kinematics
