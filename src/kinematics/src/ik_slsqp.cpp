#include "bodyfollow/kinematics/ik_slsqp.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace bodyfollow::kinematics {
namespace {

// SLSQP hands over to damped least squares once every error is below this many tolerances:
// its last iterations converge no faster than Gauss–Newton steps and cost more.
constexpr double kHandOverFactor = 100.0;

}  // namespace

void IkSlsqp::OptDeleter::operator()(nlopt_opt_s* opt) const {
  nlopt_destroy(opt);
}

IkSlsqp::IkSlsqp(int dof, double tolerance, double orientation_weight)
    : opt_(nlopt_create(NLOPT_LD_SLSQP, static_cast<unsigned>(dof))),
      dof_(dof),
      weight_(orientation_weight),
      q_(dof) {
  if (!opt_) {
    throw std::runtime_error("IkSlsqp: nlopt_create(SLSQP, " + std::to_string(dof) + ") failed");
  }
  // f ≤ ½a² with a = the hand-over error, in position and (weighted) in orientation.
  const double a = kHandOverFactor * tolerance * std::min(1.0, orientation_weight);
  stop_value_ = 0.5 * a * a;
  nlopt_set_stopval(opt_.get(), stop_value_);
}

IkSlsqp::~IkSlsqp() = default;
IkSlsqp::IkSlsqp(IkSlsqp&&) noexcept = default;
IkSlsqp& IkSlsqp::operator=(IkSlsqp&&) noexcept = default;

double IkSlsqp::objective(unsigned /*n*/, const double* x, double* gradient, void* data) {
  return static_cast<IkSlsqp*>(data)->evaluate(x, gradient);
}

double IkSlsqp::evaluate(const double* x, double* gradient) {
  if (evaluations_left_ <= 0 || !budget_->take()) {
    nlopt_force_stop(opt_.get());
    if (gradient != nullptr) {
      for (int i = 0; i < dof_; ++i) gradient[i] = 0.0;
    }
    return best_f_;
  }
  --evaluations_left_;
  for (int i = 0; i < dof_; ++i) q_[i] = x[i];
  chain_->forward_and_jacobian(q_, X_, J_);
  const Eigen::Vector3d dp = X_RG_->translation() - X_.translation();
  const Eigen::Matrix3d M = X_RG_->linear() * X_.linear().transpose();
  const double cos_theta = std::clamp(0.5 * (M.trace() - 1.0), -1.0, 1.0);
  const double w2 = weight_ * weight_;
  const double f = 0.5 * dp.squaredNorm() + w2 * (1.0 - cos_theta);
  if (gradient != nullptr) {
    const Eigen::Vector3d s(0.5 * (M(2, 1) - M(1, 2)), 0.5 * (M(0, 2) - M(2, 0)),
                            0.5 * (M(1, 0) - M(0, 1)));
    for (int i = 0; i < dof_; ++i) {
      gradient[i] = -J_.col(i).head<3>().dot(dp) - w2 * J_.col(i).tail<3>().dot(s);
    }
  }
  if (f < best_f_) {
    best_f_ = f;
    for (int i = 0; i < dof_; ++i) best_x_[static_cast<std::size_t>(i)] = x[i];
  }
  return f;
}

void IkSlsqp::run(const Chain& chain, const Pose& X_RG, const IkBox& box, JointVector& q,
                  int max_evaluations, IkBudgetTracker& budget) {
  box.project(q);
  chain_ = &chain;
  X_RG_ = &X_RG;
  budget_ = &budget;
  evaluations_left_ = max_evaluations;
  best_f_ = std::numeric_limits<double>::infinity();
  for (int i = 0; i < dof_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    x_[k] = q[i];
    best_x_[k] = q[i];
    lower_[k] = box.lower[i];
    upper_[k] = box.upper[i];
  }
  // Set per run rather than once: the callback's data is `this`, which moves with the object.
  nlopt_set_min_objective(opt_.get(), &IkSlsqp::objective, this);
  nlopt_set_lower_bounds(opt_.get(), lower_.data());
  nlopt_set_upper_bounds(opt_.get(), upper_.data());
  nlopt_set_maxeval(opt_.get(), max_evaluations + 1);  // our own count stops it first
  double f = 0.0;
  (void)nlopt_optimize(opt_.get(), x_.data(), &f);  // any outcome: keep the best evaluated
  for (int i = 0; i < dof_; ++i) q[i] = best_x_[static_cast<std::size_t>(i)];
  box.project(q);
}

}  // namespace bodyfollow::kinematics
