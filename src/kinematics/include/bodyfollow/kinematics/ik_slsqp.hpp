#pragma once
// The nonlinear-programming formulation of IK, solved by NLopt's SLSQP:
//   minimise f(q) = ½‖p_RG − p_RT(q)‖² + w²·(1 − cos θ(q))   subject to lower ≤ q ≤ upper,
// θ the angle of R_RG·R_RTᵀ. Unlike the rotation-vector error, 1 − cos θ has an exact,
// cheap gradient, which SLSQP's line search needs:
//   ∇f = −J_vᵀ Δp − w² J_ωᵀ s,   s = ½ vee(M − Mᵀ) = sin θ · axis,   M = R_RG·R_RTᵀ.
// NLopt's C interface is used (no exceptions); the optimiser object and all vectors are made
// once. NLopt's SLSQP itself mallocs its work array on every run (measured: one malloc per
// nlopt_optimize call), so this strategy is kept off the tracking path.
#include <array>
#include <memory>

#include "bodyfollow/kinematics/chain.hpp"
#include "bodyfollow/kinematics/ik_box.hpp"
#include "bodyfollow/kinematics/ik_budget.hpp"

struct nlopt_opt_s;  // NLopt's optimiser (nlopt.h), kept out of this header

namespace bodyfollow::kinematics {

class IkSlsqp {
 public:
  IkSlsqp(int dof, double tolerance, double orientation_weight);
  ~IkSlsqp();
  IkSlsqp(IkSlsqp&&) noexcept;
  IkSlsqp& operator=(IkSlsqp&&) noexcept;
  IkSlsqp(const IkSlsqp&) = delete;
  IkSlsqp& operator=(const IkSlsqp&) = delete;

  // Runs SLSQP from q inside `box` for at most max_evaluations evaluations (each takes one
  // iteration from `budget`) and leaves in q the best point it evaluated. It stops early
  // once f is small enough that a few damped least squares steps finish the job.
  void run(const Chain& chain, const Pose& X_RG, const IkBox& box, JointVector& q,
           int max_evaluations, IkBudgetTracker& budget);

 private:
  struct OptDeleter {
    void operator()(nlopt_opt_s* opt) const;
  };
  static double objective(unsigned n, const double* x, double* gradient, void* data);
  double evaluate(const double* x, double* gradient);

  std::unique_ptr<nlopt_opt_s, OptDeleter> opt_;
  int dof_;
  double weight_;
  double stop_value_;
  std::array<double, kMaxChainDof> x_{}, lower_{}, upper_{}, best_x_{};
  double best_f_ = 0.0;
  // Per run: what the objective reads.
  const Chain* chain_ = nullptr;
  const Pose* X_RG_ = nullptr;
  IkBudgetTracker* budget_ = nullptr;
  int evaluations_left_ = 0;
  JointVector q_;
  Pose X_ = Pose::Identity();
  Jacobian J_;
};

}  // namespace bodyfollow::kinematics
