#include "bodyfollow/kinematics/ik_solver.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>

#include "bodyfollow/core/config_schema.hpp"

namespace bodyfollow::kinematics {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.141592653589793;
// Tracking: when one step covers at least this fraction of the way to the nearest solution,
// every joint is slowed alike (the arm keeps its joint-space path); below it, the step goes
// as close as it can instead (greedy, so a jumped target is approached directly).
constexpr double kSlowDownAtLeast = 0.5;
// Iterations of each damped least squares run of the look-ahead.
constexpr int kLookaheadIterations = 8;
// Iterations of the damped least squares run that keeps the elbow bent.
constexpr int kElbowIterations = 20;
// The elbow joint is found by name: TIAGo's arm_{side}_4_joint.
constexpr std::string_view kElbowSuffix = "_4_joint";

bool is_finite(const Pose& X) {
  return X.translation().allFinite() && X.linear().allFinite();
}

const IkConfig& validated(const IkConfig& config) {
  const std::vector<config::Problem> problems = config::validate(config, "ik");
  if (!problems.empty()) {
    std::string message = "IkSolver: invalid configuration:";
    for (const config::Problem& p : problems) {
      message += "\n  ";
      message += p.path;
      message += ": ";
      message += p.message;
    }
    throw std::invalid_argument(message);
  }
  return config;
}

const Chain& nonempty(const Chain& chain) {
  if (chain.dof() < 1) {
    throw std::invalid_argument("IkSolver: chain " + chain.root() + " -> " + chain.tip() +
                                " has no movable joints");
  }
  return chain;
}

}  // namespace

IkSolver::IkSolver(Chain chain, const IkConfig& config)
    : chain_(std::move(chain)),
      config_(validated(config)),
      dls_(config.tolerance, config.orientation_weight),
      sqp_(config.tolerance, config.orientation_weight),
      random_(static_cast<std::uint64_t>(config.seed)) {
  (void)nonempty(chain_);
  const int n = chain_.dof();
  for (int i = 0; i < n; ++i) {
    const std::string& name = chain_.joint_names()[static_cast<std::size_t>(i)];
    if (name.ends_with(kElbowSuffix)) elbow_ = i;
  }
  limits_.lower.resize(n);
  limits_.upper.resize(n);
  sample_lower_.resize(n);
  sample_upper_.resize(n);
  margin_.resize(n);
  max_speed_.resize(n);
  speed_scale_.resize(n);
  for (int i = 0; i < n; ++i) {
    const JointLimits& l = chain_.limits()[static_cast<std::size_t>(i)];
    const bool prismatic =
        chain_.segments()[static_cast<std::size_t>(i)].type == JointType::prismatic;
    limits_.lower[i] = l.lower;
    limits_.upper[i] = l.upper;
    sample_lower_[i] = std::isfinite(l.lower) ? l.lower : -kPi;
    sample_upper_[i] = std::isfinite(l.upper) ? l.upper : kPi;
    margin_[i] = prismatic ? config_.teleop.prismatic_limit_margin : config_.teleop.limit_margin;
    // No velocity limit in the model: only the jump rule bounds the step.
    max_speed_[i] = l.velocity > 0.0 ? l.velocity * config_.teleop.velocity_scale : kInfinity;
    speed_scale_[i] = l.velocity > 0.0 ? l.velocity : 1.0;
  }
}

void IkSolver::random_configuration(JointVector& q) {
  for (int i = 0; i < chain_.dof(); ++i) q[i] = random_.uniform(sample_lower_[i], sample_upper_[i]);
}

void IkSolver::finish(IkResult& result, const PoseError& error) const {
  result.position_error = error.position_norm();
  result.orientation_error = error.orientation_norm();
}

IkResult IkSolver::solve(const Pose& X_RG, const JointVector& seed, IkClock clock) {
  return solve(X_RG, seed, IkBudget{config_.max_iterations, config_.timeout, clock});
}

IkResult IkSolver::solve(const Pose& X_RG, const JointVector& seed, const IkBudget& budget) {
  IkResult result;
  result.q = seed;
  if (seed.size() != chain_.dof() || !seed.allFinite()) return result;
  limits_.project(result.q);
  if (!is_finite(X_RG)) return result;

  IkBudgetTracker tracker(budget);
  random_.reseed(static_cast<std::uint64_t>(config_.seed));
  const JointVector start = result.q;
  JointVector q = start;
  // The closest configuration so far, returned when no solution is found.
  double best_error = kInfinity;
  PoseError best_pose_error;
  // Among solutions (distance, manipulability): the best score so far.
  bool have_solution = false;
  double best_score = -kInfinity;
  result.status = IkStatus::not_found;

  const int slsqp_period = config_.dls_attempts_per_slsqp + 1;
  for (int attempt = 0; !tracker.exhausted(); ++attempt) {
    if (attempt > 0) random_configuration(q);
    const bool slsqp =
        config_.strategy == IkStrategy::slsqp_only ||
        (config_.strategy == IkStrategy::interleaved && attempt > 0 && attempt % slsqp_period == 0);
    if (slsqp) sqp_.run(chain_, X_RG, limits_, q, config_.slsqp_evaluations, tracker);
    // After SQP the same call polishes its result to the tolerance.
    (void)dls_.run(chain_, X_RG, limits_, q, config_.iterations_per_attempt, tracker);
    if (!dls_.evaluated()) break;
    ++result.attempts;
    const PoseError& error = dls_.error();
    if (!dls_.within_tolerance(error)) {
      if (!have_solution && dls_.weighted_error() < best_error) {
        best_error = dls_.weighted_error();
        best_pose_error = error;
        result.q = q;
      }
      continue;
    }
    if (config_.solve_type == IkSolveType::speed) {
      result.q = q;
      result.status = IkStatus::solved;
      best_pose_error = error;
      break;
    }
    const double score =
        config_.solve_type == IkSolveType::distance ? -(q - start).squaredNorm() : [&] {
          const Manipulability m = manipulability(dls_.jacobian());
          return m.sigma_max > 0.0 ? m.sigma_min / m.sigma_max : 0.0;
        }();
    if (!have_solution || score > best_score) {
      have_solution = true;
      best_score = score;
      best_pose_error = error;
      result.q = q;
      result.status = IkStatus::solved;
    }
  }
  result.iterations = tracker.used();
  finish(result, best_pose_error);
  return result;
}

bool IkSolver::held_by_step(const JointVector& q, const IkBox& step_box,
                            const JointVector& start) const {
  // A joint on a face of the one-step box that is not a face of the limits box, with the
  // error still falling outward: only the velocity limit holds it.
  const JointVector descent = dls_.descent_direction();
  IkBox reach_box;
  (void)tracking_box(start, kInfinity, reach_box);
  for (int i = 0; i < chain_.dof(); ++i) {
    if (q[i] <= step_box.lower[i] && step_box.lower[i] > reach_box.lower[i] && descent[i] < 0.0) {
      return true;
    }
    if (q[i] >= step_box.upper[i] && step_box.upper[i] < reach_box.upper[i] && descent[i] > 0.0) {
      return true;
    }
  }
  return false;
}

bool IkSolver::tracking_box(const JointVector& q_current, double dt, IkBox& box) const {
  const int n = chain_.dof();
  box.lower.resize(n);
  box.upper.resize(n);
  for (int i = 0; i < n; ++i) {
    const double l = limits_.lower[i];
    const double u = limits_.upper[i];
    double lo_margin = l + margin_fraction_ * margin_[i];
    double hi_margin = u - margin_fraction_ * margin_[i];
    if (lo_margin > hi_margin) lo_margin = hi_margin = 0.5 * (l + u);
    const double step = max_speed_[i] * dt;
    const double q = q_current[i];
    // Toward a limit: not past the margin, not more than a step; a joint already inside the
    // margin (or just past its limit) may stay or move inward, never further out.
    box.lower[i] = std::max(l, std::min(q, std::max(lo_margin, q - step)));
    box.upper[i] = std::min(u, std::max(q, std::min(hi_margin, q + step)));
    if (!(box.lower[i] <= box.upper[i])) return false;
  }
  return true;
}

IkResult IkSolver::track(const Pose& X_RG, const JointVector& q_current, double dt, IkClock clock) {
  return track(X_RG, q_current, dt,
               IkBudget{config_.teleop.max_iterations, config_.teleop.timeout, clock});
}

IkResult IkSolver::track(const Pose& X_RG, const JointVector& q_current, double dt,
                         const IkBudget& budget) {
  if (!history_.continues(q_current, dt)) history_.reset();
  Pose X_future;
  const int lookahead = config_.teleop.lookahead_steps;
  const bool anticipate =
      lookahead > 0 && is_finite(X_RG) && history_.predict(X_RG, lookahead, X_future);
  IkBudgetTracker tracker(budget);
  margin_fraction_ = 1.0;
  IkResult result = track_step(X_RG, q_current, dt, tracker, anticipate ? &X_future : nullptr);
  const double yield = config_.teleop.margin_yield;
  if (yield > 0.0 &&
      (result.status == IkStatus::step_limited || result.status == IkStatus::unreachable)) {
    // Soft margins: the target cannot be reached this step outside the margins; may it be
    // inside them (never past a limit)?
    margin_fraction_ = 1.0 - yield;
    IkResult inside = track_step(X_RG, q_current, dt, tracker, anticipate ? &X_future : nullptr);
    margin_fraction_ = 1.0;
    inside.iterations = tracker.used();
    // Inside the margins: adopted if it reaches the target, or if it moves toward a solution
    // (within the limits) where outside them the error had a local minimum, stuck at a
    // margin. A target out of reach altogether keeps the margins.
    if (inside.status == IkStatus::solved ||
        (result.status == IkStatus::unreachable && inside.status == IkStatus::step_limited &&
         nearest_converged_)) {
      result = inside;
    } else {
      result.iterations = tracker.used();
    }
  }
  if (result.status == IkStatus::invalid_input) {
    history_.reset();
  } else {
    history_.record(X_RG, result.q, dt);
  }
  return result;
}

double IkSolver::future_miss(const JointVector& q, const Pose& X_future, double horizon,
                             int iterations, IkBudgetTracker& tracker) {
  IkBox future_box;
  if (!tracking_box(q, horizon, future_box)) return kInfinity;
  JointVector q_future = q;
  const DlsStop s =
      dls_.run(chain_, X_future, future_box, q_future, iterations, tracker, nullptr, &speed_scale_);
  if (!dls_.evaluated()) return kInfinity;
  return s == DlsStop::converged ? 0.0 : dls_.weighted_error();
}

bool IkSolver::steer_toward(const Pose& X_RG, const Pose& X_future, const JointVector& start,
                            const IkBox& step_box, double dt, int iterations,
                            IkBudgetTracker& tracker, JointVector& q, PoseError& error) {
  const double steps = static_cast<double>(config_.teleop.lookahead_steps);
  // How far from the predicted target q stays in the look-ahead's time at the velocity limits.
  const double miss = future_miss(q, X_future, steps * dt, iterations, tracker);
  if (miss == 0.0) return false;
  // Out of reach: head, within this step's self-motion, for the closest the predicted target
  // can be approached from here in that time, and keep that if it misses the prediction by
  // less.
  IkBox future_box;
  if (!tracking_box(start, (steps + 1.0) * dt, future_box)) return false;
  JointVector q_future = start;
  (void)dls_.run(chain_, X_future, future_box, q_future, iterations, tracker, nullptr,
                 &speed_scale_);
  if (!dls_.evaluated()) return false;
  const JointVector toward = (q_future - start) / (steps + 1.0);
  JointVector q_steered = start;
  const DlsStop s =
      dls_.run(chain_, X_RG, step_box, q_steered, iterations, tracker, &toward, &speed_scale_);
  if (!dls_.evaluated() || s != DlsStop::converged) return false;
  const PoseError steered_error = dls_.error();
  if (!(future_miss(q_steered, X_future, steps * dt, iterations, tracker) < miss)) return false;
  q = q_steered;
  error = steered_error;
  return true;
}

void IkSolver::keep_elbow_bent(const Pose& X_RG, const JointVector& start, const IkBox& step_box,
                               IkBudgetTracker& tracker, JointVector& q, IkResult& result) {
  // Near the straight arm the elbow has two ways on: bent one way or the other (with the upper
  // arm turned about half a turn). Below the straight arm its range ends within 0.4 rad
  // (TIAGo's arm_4 >= -0.39), above it has 2.3 rad. Where the target can be followed either
  // way a local step takes whichever its least squares lands on, and on the short side the
  // arm meets the limit as soon as the target asks the elbow to bend more, with the other way
  // half a turn of the upper arm off (docs/ik-experiments.md, "Where the straight arm is"). So a
  // step that bends the elbow toward its lower limit there is replaced by one within the step that
  // does not, if that reaches the target. Short of the straight arm that is a self-motion keeping
  // the elbow bent (the straight-arm angle moves with the other joints): the arm passes the
  // target's closest approach to the straight arm still bent the long way.
  const int e = elbow_;
  if (!(q[e] < config_.teleop.elbow_straight_band) || !(q[e] < start[e])) return;
  IkBox box = step_box;  // start lies in it: with the elbow floored there it is still a box
  box.lower[e] = start[e];
  JointVector q_bent = start;
  q_bent[e] = 2.0 * start[e] - q[e];  // as far above as the step went below
  box.project(q_bent);
  const DlsStop stop =
      dls_.run(chain_, X_RG, box, q_bent, kElbowIterations, tracker, nullptr, &speed_scale_);
  if (!dls_.evaluated() || stop != DlsStop::converged) return;
  q = q_bent;
  finish(result, dls_.error());
  result.status = IkStatus::solved;
}

IkResult IkSolver::track_step(const Pose& X_RG, const JointVector& q_current, double dt,
                              IkBudgetTracker& tracker, const Pose* X_future) {
  IkResult result;
  result.q = q_current;
  if (q_current.size() != chain_.dof() || !q_current.allFinite() || !is_finite(X_RG) ||
      !(dt > 0.0) || !std::isfinite(dt)) {
    return result;
  }
  IkBox step_box;
  if (!tracking_box(q_current, dt, step_box)) return result;
  IkBox reach_box;  // the same limits and margins, without the one-step bound
  (void)tracking_box(q_current, kInfinity, reach_box);

  JointVector start = q_current;
  step_box.project(start);  // a joint just past its limit comes back within this step
  // While the target moves, drift toward mid-range in the null space of the pose: at a
  // limit, posture_gain of one step's motion. It steers the redundant joints away from limits
  // and, where a singular crossing leaves a choice of branch, toward the roomier one.
  JointVector posture(chain_.dof());
  for (int i = 0; i < chain_.dof(); ++i) {
    const double half_range = 0.5 * (sample_upper_[i] - sample_lower_[i]);
    const double mid = 0.5 * (sample_upper_[i] + sample_lower_[i]);
    const double step = std::min(max_speed_[i] * dt, half_range);
    posture[i] = -config_.teleop.posture_gain * step * (start[i] - mid) / half_range;
  }
  // The nearest solution (or, out of reach, the nearest closest configuration) from here,
  // with a third of the iterations kept for the greedy step below...
  const int iterations = config_.teleop.max_iterations;
  JointVector q = start;
  const DlsStop stop =
      dls_.run(chain_, X_RG, reach_box, q, std::max(1, iterations - iterations / 3), tracker,
               config_.teleop.posture_gain > 0.0 ? &posture : nullptr, &speed_scale_);
  result.attempts = 1;
  nearest_converged_ = stop == DlsStop::converged;
  if (!dls_.evaluated()) {
    result.q = start;
    result.iterations = tracker.used();
    result.status = IkStatus::budget_exhausted;
    return result;
  }
  // ... then as much of the way there as one step allows.
  const JointVector delta = q - start;
  double fraction = 1.0;
  for (int i = 0; i < chain_.dof(); ++i) {
    if (delta[i] > 0.0) fraction = std::min(fraction, (step_box.upper[i] - start[i]) / delta[i]);
    if (delta[i] < 0.0) fraction = std::min(fraction, (step_box.lower[i] - start[i]) / delta[i]);
  }
  bool settled = false;
  if (fraction >= 1.0) {
    finish(result, dls_.error());
    switch (stop) {
      case DlsStop::converged:
        result.status = IkStatus::solved;
        break;
      case DlsStop::stalled:
        result.status = IkStatus::unreachable;  // a local minimum of the error: the closest
        break;
      case DlsStop::budget:
      case DlsStop::attempt_limit:
        result.status = IkStatus::budget_exhausted;
        break;
    }
    settled = true;
    if (X_future != nullptr && stop == DlsStop::converged) {
      PoseError steered_error;
      if (steer_toward(X_RG, *X_future, start, step_box, dt, kLookaheadIterations, tracker, q,
                       steered_error)) {
        finish(result, steered_error);
      }
    }
  } else {
    // The nearest solution lies beyond one step: first look for a solution inside the step
    // (the posture drift, or the damped path to the far solution, may have overshot one
    // that is within reach), and failing that decide how to move toward it.
    JointVector q_greedy = start;
    const DlsStop greedy =
        dls_.run(chain_, X_RG, step_box, q_greedy, iterations, tracker, nullptr, &speed_scale_);
    if (dls_.evaluated() && greedy == DlsStop::converged) {
      q = q_greedy;
      finish(result, dls_.error());
      result.status = IkStatus::solved;
      settled = true;
    } else if (dls_.evaluated() && fraction < kSlowDownAtLeast) {
      // Far beyond one step (the target jumped, or the nearest solution lies far along a
      // slow joint): slowing every joint alike would crawl. Get as close as this step
      // allows instead: the same least squares inside the one-step box.
      q = q_greedy;
      finish(result, dls_.error());
      if (greedy == DlsStop::stalled && !held_by_step(q, step_box, start)) {
        // No joint is held back by the step: this is where the error is least around
        // here; the far solution would need a reconfiguration, not a step.
        result.status = IkStatus::unreachable;
      } else {
        result.status = IkStatus::step_limited;
      }
      settled = true;
    }
  }
  if (!settled) {
    // Every joint slowed alike: the arm keeps to the joint-space path it would have taken
    // and catches up when the target slows.
    q = start + fraction * delta;
    step_box.project(q);  // rounding
    Pose X_RT;
    chain_.forward(q, X_RT);
    result.status = IkStatus::step_limited;
    finish(result, pose_error(X_RG, X_RT));
  }
  if (elbow_ >= 0 && config_.teleop.elbow_straight_band > 0.0) {
    keep_elbow_bent(X_RG, start, step_box, tracker, q, result);
  }
  result.iterations = tracker.used();
  result.q = q;
  if ((q - q_current).norm() > config_.teleop.max_joint_jump) {
    result.status = IkStatus::jump_rejected;
    result.q = q_current;
  }
  return result;
}

}  // namespace bodyfollow::kinematics
