#include "bodyfollow/kinematics/ik_dls.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace bodyfollow::kinematics {
namespace {

// Levenberg–Marquardt damping λ (units of J_w J_wᵀ, m²): start mild, shrink on success so
// that the last steps are Gauss–Newton steps, grow on failure.
constexpr double kInitialDamping = 1e-3;
constexpr double kMinDamping = 1e-10;
constexpr double kMaxDamping = 1e2;
constexpr double kDampingDown = 0.25;
constexpr double kDampingUp = 8.0;
// A step longer than this (rad or m, largest joint) is shortened: the linearisation is not
// worth trusting further, and a long step mostly lands on a box face.
constexpr double kMaxStep = 0.8;
// A step shorter than this everywhere means q is a constrained stationary point ...
constexpr double kMinStep = 1e-13;
// ... and so does one for which the linear model promises less than this fraction.
constexpr double kMinPromisedDecrease = 1e-4;
// Moving onto the box joint by joint must keep this fraction of the promised decrease;
// otherwise the step is shortened to the first face instead, which keeps its direction.
constexpr double kProjectionKeeps = 0.25;

using Vector6d = Eigen::Matrix<double, 6, 1>;

Vector6d weighted(const PoseError& e, double w) {
  Vector6d v;
  v << e.position, w * e.orientation;
  return v;
}

}  // namespace

double IkDls::predicted_squared_error(const JointVector& dq) const {
  Vector6d r = weighted(error_, weight_);
  r.head<3>() -= J_.topRows<3>() * dq;
  r.tail<3>() -= weight_ * (J_.bottomRows<3>() * dq);
  return r.squaredNorm();
}

JointVector IkDls::descent_direction() const {
  Jacobian Jw = J_;
  Jw.bottomRows<3>() *= weight_;
  return Jw.transpose() * weighted(error_, weight_);
}

void IkDls::step(const JointVector& q, const IkBox& box, double lambda, const JointVector* posture,
                 const JointVector* scale, JointVector& dq) const {
  const int n = static_cast<int>(q.size());
  // With a joint scale s the step is solved for Δq/s: least-norm in Σ(Δq_i/s_i)².
  Jacobian Jf = J_;
  Jf.bottomRows<3>() *= weight_;
  if (scale != nullptr) {
    for (int j = 0; j < n; ++j) Jf.col(j) *= (*scale)[j];
  }
  const Vector6d e = weighted(error_, weight_);
  std::array<bool, kMaxChainDof> blocked{};
  // Joints on a box face whose step points out of the box are taken out and the step is
  // solved again for the rest: at most one pass per joint, usually one or two in all.
  Eigen::LLT<Eigen::Matrix<double, 6, 6>> llt;
  for (int pass = 0; pass <= n; ++pass) {
    Eigen::Matrix<double, 6, 6> A = Jf.lazyProduct(Jf.transpose());
    A.diagonal().array() += lambda;
    llt.compute(A);
    const Vector6d y = llt.solve(e);
    dq.noalias() = Jf.transpose() * y;
    bool changed = false;
    for (int j = 0; j < n; ++j) {
      const std::size_t k = static_cast<std::size_t>(j);
      if (blocked[k]) continue;
      if ((q[j] <= box.lower[j] && dq[j] < 0.0) || (q[j] >= box.upper[j] && dq[j] > 0.0)) {
        blocked[k] = true;
        Jf.col(j).setZero();
        changed = true;
      }
    }
    if (!changed) break;
  }
  if (posture != nullptr) {
    // The posture motion projected onto the (damped) null space of the free joints,
    // z − J_Fᵀ(J_F J_Fᵀ + λI)⁻¹ J_F z: it leaves the pose unchanged to first order.
    JointVector z = *posture;
    for (int j = 0; j < n; ++j) {
      if (blocked[static_cast<std::size_t>(j)]) z[j] = 0.0;
      if (scale != nullptr) z[j] /= (*scale)[j];
    }
    const Vector6d Jz = Jf * z;
    dq += z - Jf.transpose() * llt.solve(Jz);
  }
  if (scale != nullptr) dq.array() *= scale->array();
  const double longest = dq.cwiseAbs().maxCoeff();
  if (longest > kMaxStep) dq *= kMaxStep / longest;
}

DlsStop IkDls::run(const Chain& chain, const Pose& X_RG, const IkBox& box, JointVector& q,
                   int max_iterations, IkBudgetTracker& budget, const JointVector* posture,
                   const JointVector* scale) {
  box.project(q);
  evaluated_ = false;
  if (!budget.take()) return DlsStop::budget;
  evaluated_ = true;
  chain.forward_and_jacobian(q, X_, J_);
  error_ = pose_error(X_RG, X_);
  weighted_error_ = error_.weighted_squared(weight_);

  const int n = static_cast<int>(q.size());
  JointVector dq(n);
  JointVector q_trial(n);
  double lambda = kInitialDamping;
  int used = 1;
  while (true) {
    if (within_tolerance(error_)) return DlsStop::converged;
    if (used >= max_iterations) return DlsStop::attempt_limit;
    step(q, box, lambda, used == 1 ? posture : nullptr, scale, dq);
    if (!(dq.cwiseAbs().maxCoeff() >= kMinStep)) return DlsStop::stalled;  // also NaN
    // Stationary if even the linear model promises almost nothing: stop without spending an
    // evaluation (and without climbing λ through a dozen rejected steps).
    const double promised = weighted_error_ - predicted_squared_error(dq);
    if (!(promised > kMinPromisedDecrease * weighted_error_)) return DlsStop::stalled;
    q_trial = q + dq;
    box.project(q_trial);
    if (weighted_error_ - predicted_squared_error(q_trial - q) < kProjectionKeeps * promised) {
      double t = 1.0;
      for (int j = 0; j < n; ++j) {
        if (dq[j] > 0.0) t = std::min(t, (box.upper[j] - q[j]) / dq[j]);
        if (dq[j] < 0.0) t = std::min(t, (box.lower[j] - q[j]) / dq[j]);
      }
      q_trial = q + t * dq;
      box.project(q_trial);  // rounding
    }
    if (!budget.take()) return DlsStop::budget;
    ++used;
    chain.forward_and_jacobian(q_trial, X_trial_, J_trial_);
    const PoseError e_trial = pose_error(X_RG, X_trial_);
    const double E_trial = e_trial.weighted_squared(weight_);
    if (E_trial < weighted_error_) {
      q = q_trial;
      std::swap(X_, X_trial_);
      std::swap(J_, J_trial_);
      error_ = e_trial;
      weighted_error_ = E_trial;
      lambda = std::max(lambda * kDampingDown, kMinDamping);
    } else {
      lambda *= kDampingUp;
      if (lambda > kMaxDamping) return DlsStop::stalled;
    }
  }
}

}  // namespace bodyfollow::kinematics
