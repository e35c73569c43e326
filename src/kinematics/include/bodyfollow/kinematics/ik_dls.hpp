#pragma once
// Box-constrained damped least squares (Levenberg–Marquardt) on the 6-D pose error, with the
// project's analytic Jacobian: the work-horse of both one-shot solves and tracking steps.
//
// Each step solves (J_F J_Fᵀ + λI) y = e, Δq = J_Fᵀ y on the weighted error e = (Δp, w·θ),
// where J_F is J without the columns of joints that sit on a box face and are pushed outward
// (a small active set), and moves onto the box. A step that lowers the error is kept and λ
// shrinks (the last steps are Gauss–Newton steps: quadratic convergence); one that does not
// is retried with a larger λ. A step whose linear model promises almost nothing ends the run
// at once: q is a (box-constrained) stationary point. Allocation-free.
#include <cstdint>

#include "bodyfollow/kinematics/chain.hpp"
#include "bodyfollow/kinematics/ik_box.hpp"
#include "bodyfollow/kinematics/ik_budget.hpp"
#include "bodyfollow/kinematics/ik_pose_error.hpp"

namespace bodyfollow::kinematics {

enum class DlsStop : std::uint8_t {
  converged,      // within tolerance
  stalled,        // no step lowers the error: a (box-constrained) local minimum
  attempt_limit,  // max_iterations of this run spent, still descending
  budget,         // the solve's budget is spent
};

class IkDls {
 public:
  IkDls(double tolerance, double orientation_weight)
      : tolerance_(tolerance), weight_(orientation_weight) {}

  // Minimises the weighted pose error over q in `box`, from q (projected onto the box first).
  // Every forward kinematics + Jacobian evaluation takes one iteration from `budget`; this
  // run takes at most max_iterations of them. On return q, error() and jacobian() agree,
  // unless the budget was spent before the first evaluation (then evaluated() is false).
  // `posture`, if given, is a joint motion wanted in the null space of the pose: the first
  // step adds it, projected onto that null space (tracking's drift toward mid-range).
  // `scale`, if given (s_i > 0), makes every step least-norm in Σ(Δq_i/s_i)² instead of
  // ΣΔq_i² (tracking: s = each joint's speed limit, so a slow joint is asked for less).
  DlsStop run(const Chain& chain, const Pose& X_RG, const IkBox& box, JointVector& q,
              int max_iterations, IkBudgetTracker& budget, const JointVector* posture = nullptr,
              const JointVector* scale = nullptr);

  [[nodiscard]] bool evaluated() const { return evaluated_; }
  [[nodiscard]] const PoseError& error() const { return error_; }
  [[nodiscard]] const Jacobian& jacobian() const { return J_; }
  [[nodiscard]] double weighted_error() const { return weighted_error_; }
  [[nodiscard]] bool within_tolerance(const PoseError& e) const {
    return e.position_norm() <= tolerance_ && e.orientation_norm() <= tolerance_;
  }
  // Δq that lowers the weighted error fastest at the last q (−gradient / 2): J_wᵀ·e_w.
  [[nodiscard]] JointVector descent_direction() const;

 private:
  void step(const JointVector& q, const IkBox& box, double lambda, const JointVector* posture,
            const JointVector* scale, JointVector& dq) const;
  // ‖e_w − J_w·Δq‖²: the weighted squared error the linearisation predicts after Δq.
  [[nodiscard]] double predicted_squared_error(const JointVector& dq) const;

  double tolerance_;
  double weight_;
  Pose X_ = Pose::Identity();
  Jacobian J_;
  PoseError error_;
  double weighted_error_ = 0.0;
  bool evaluated_ = false;
  Pose X_trial_ = Pose::Identity();
  Jacobian J_trial_;
};

}  // namespace bodyfollow::kinematics
