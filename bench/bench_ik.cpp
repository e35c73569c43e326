// `bodyfollow bench ik`: arm inverse kinematics, ours (IkSolver) vs KDL ChainIkSolverPos_NR_JL
// and ChainIkSolverPos_LMA, in the same run on the same targets (docs/ik.md).
//
// One-shot, the TRAC-IK method: N configurations uniform within the limits -> FK -> IK from
// the mid-range seed, tolerance 1e-5 on every component of the 6-D error (KDL's
// Equal(Twist)), timeout 5 ms, failures counted at the full timeout. As in TRAC-IK's own
// comparison, a KDL solver is called one iteration budget at a time, continuing from its last
// result, until it succeeds or the timeout passes.
//
// Tracking: seeded smooth random paths at 100 Hz, each step solved from the previous
// solution; besides time and solve rate, the largest per-step joint change (flips).
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "bodyfollow/bench/bench.hpp"
#include "bodyfollow/bench/harness.hpp"
#include "bodyfollow/bench/kdl_reference.hpp"
#include "bodyfollow/config/app_config.hpp"
#include "bodyfollow/config/yaml_reader.hpp"
#include "bodyfollow/kinematics/ik_random.hpp"
#include "bodyfollow/kinematics/ik_solver.hpp"
#include "bodyfollow/kinematics/named_chains.hpp"
#include "data_paths.hpp"

namespace bodyfollow::bench {
namespace {

using kinematics::Chain;
using kinematics::JointVector;
using kinematics::Pose;

// The chains issue 4 names: both 7-DoF arms to the tool link and to the grasping frame, and
// the 8-DoF chains with torso_lift_joint.
const std::vector<std::string> kIkChains{"right_arm",  "left_arm",   "right_grasp",
                                         "left_grasp", "right_body", "left_body"};

enum class PathStyle { teleop, sweep };  // tracking workloads, see joint_path()

struct IkBenchOptions {
  std::string urdf = app::default_urdf().string();
  std::string chains = "all";
  std::string solvers = "ours,kdl_nr_jl,kdl_lma";
  int samples = 10000;
  int paths = 20;
  int steps = 2000;
  double timeout_ms = 5.0;
  double tolerance = 1e-5;
  PathStyle path_style = PathStyle::teleop;
  int seed = 1;
  bool skip_oneshot = false;
  bool skip_tracking = false;
  std::string config;  // an AppConfig YAML whose `ik` section configures ours
  bool json = false;
  int show_misses = 0;  // print this many unsolved tracking steps per chain and solver
};

constexpr double kTrackingDt = 0.01;    // 100 Hz
constexpr double kFlipThreshold = 0.1;  // rad: a per-step joint change above this is a jump

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
double clock_now(void* /*context*/) {
  return now_s();
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');) {
    if (!part.empty()) parts.push_back(part);
  }
  return parts;
}

// The bench's one success criterion for every solver: each of the six error components
// within tolerance (TRAC-IK's and KDL's), and every joint within its limits.
bool reaches(const Chain& chain, const Pose& X_RG, const JointVector& q, double tolerance) {
  Pose X;
  chain.forward(q, X);
  return kinematics::pose_error(X_RG, X).max_component() <= tolerance && chain.within_limits(q);
}

// ---- the solvers under test, behind one shape ------------------------------------------

class Solver {
 public:
  virtual ~Solver() = default;
  // One-shot solve from `seed` with the timeout; q_out is what the solver returned.
  virtual void solve(const Pose& X_RG, const JointVector& seed, double timeout_s,
                     JointVector& q_out) = 0;
  // One tracking step from the previous solution.
  virtual void track(const Pose& X_RG, const JointVector& previous, double timeout_s,
                     JointVector& q_out) = 0;
  // Anything the solver reports beyond the common fields (ours: its tracking statuses).
  [[nodiscard]] virtual nlohmann::json tracking_details() const { return nlohmann::json::object(); }
  // The status of the last tracking step, when the solver reports one (ours).
  [[nodiscard]] virtual std::string_view last_status() const { return {}; }
};

class OursSolver final : public Solver {
 public:
  OursSolver(const Chain& chain, const kinematics::IkConfig& config) : solver_(chain, config) {}
  void solve(const Pose& X_RG, const JointVector& seed, double timeout_s,
             JointVector& q_out) override {
    // The TRAC-IK method bounds a solve by its timeout alone.
    const kinematics::IkBudget budget{
        std::numeric_limits<int>::max(), timeout_s, {&clock_now, nullptr}};
    q_out = solver_.solve(X_RG, seed, budget).q;
  }
  void track(const Pose& X_RG, const JointVector& previous, double /*timeout_s*/,
             JointVector& q_out) override {
    // Its own tracking budget (configuration: 60 iterations, at most 1 ms).
    const kinematics::IkResult r =
        solver_.track(X_RG, previous, kTrackingDt, {&clock_now, nullptr});
    q_out = r.q;
    last_status_ = r.status;
    ++statuses_[static_cast<std::size_t>(r.status)];
  }
  [[nodiscard]] std::string_view last_status() const override {
    return kinematics::kIkStatusNames[static_cast<std::size_t>(last_status_)];
  }
  [[nodiscard]] nlohmann::json tracking_details() const override {
    nlohmann::json counts = nlohmann::json::object();
    for (std::size_t i = 0; i < statuses_.size(); ++i) {
      if (statuses_[i] > 0) counts[std::string(kinematics::kIkStatusNames[i])] = statuses_[i];
    }
    return {{"statuses", counts}};
  }

 private:
  kinematics::IkSolver solver_;
  std::array<int, kinematics::kIkStatusNames.size()> statuses_{};
  kinematics::IkStatus last_status_ = kinematics::IkStatus::solved;
};

KDL::Frame to_kdl(const Pose& X) {
  const Eigen::Matrix3d& R = X.linear();
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0),
                                  R(2, 1), R(2, 2)),
                    KDL::Vector(X.translation().x(), X.translation().y(), X.translation().z()));
}

// A KDL position solver, called until it succeeds or the timeout passes, each call continuing
// from the last result. A call that returns its input unchanged would do so forever (the
// solvers are deterministic): that ends the loop early, and the failure still counts at the
// full timeout, so the figures are those of running out the clock.
class KdlSolver : public Solver {
 public:
  KdlSolver(const kinematics::RobotModel& model, const Chain& chain, double tolerance)
      : chain_(chain),
        kdl_chain_(make_kdl_chain(model, chain.root(), chain.tip())),
        n_(static_cast<unsigned>(chain.dof())),
        tolerance_(tolerance),
        q_in_(n_),
        q_result_(n_) {}
  void solve(const Pose& X_RG, const JointVector& seed, double timeout_s,
             JointVector& q_out) override {
    run(X_RG, seed, timeout_s, q_out);
  }
  void track(const Pose& X_RG, const JointVector& previous, double timeout_s,
             JointVector& q_out) override {
    run(X_RG, previous, timeout_s, q_out);
  }

 protected:
  virtual int call(const KDL::JntArray& q_in, const KDL::Frame& X, KDL::JntArray& q_out) = 0;
  const Chain& chain_;
  KDL::Chain kdl_chain_;
  unsigned n_;

 private:
  void run(const Pose& X_RG, const JointVector& start, double timeout_s, JointVector& q_out) {
    const KDL::Frame X = to_kdl(X_RG);
    for (unsigned i = 0; i < n_; ++i) q_in_(i) = start[static_cast<int>(i)];
    const double t0 = now_s();
    q_out = start;
    while (true) {
      const int rc = call(q_in_, X, q_result_);
      for (unsigned i = 0; i < n_; ++i) q_out[static_cast<int>(i)] = q_result_(i);
      if (rc >= 0 && reaches(chain_, X_RG, q_out, tolerance_)) return;
      if (q_result_.data == q_in_.data || now_s() - t0 >= timeout_s) return;  // exact
      if (rc >= 0) return;  // converged by its own test but not ours (outside limits)
      q_in_ = q_result_;
    }
  }
  double tolerance_;
  KDL::JntArray q_in_, q_result_;
};

class KdlNrJlSolver final : public KdlSolver {
 public:
  KdlNrJlSolver(const kinematics::RobotModel& model, const Chain& chain, double tolerance)
      : KdlSolver(model, chain, tolerance),
        fk_(kdl_chain_),
        vel_(kdl_chain_),
        q_min_(limits(chain, &kinematics::JointLimits::lower)),
        q_max_(limits(chain, &kinematics::JointLimits::upper)),
        // One iteration per call, wrapped in the timed loop: TRAC-IK's way of running NR_JL.
        ik_(kdl_chain_, q_min_, q_max_, fk_, vel_, 1, tolerance) {}

 private:
  static KDL::JntArray limits(const Chain& chain, double kinematics::JointLimits::*bound) {
    KDL::JntArray values(static_cast<unsigned>(chain.dof()));
    for (unsigned i = 0; i < values.rows(); ++i) values(i) = chain.limits()[i].*bound;
    return values;
  }
  int call(const KDL::JntArray& q_in, const KDL::Frame& X, KDL::JntArray& q_out) override {
    return ik_.CartToJnt(q_in, X, q_out);
  }
  KDL::ChainFkSolverPos_recursive fk_;
  KDL::ChainIkSolverVel_pinv vel_;
  KDL::JntArray q_min_, q_max_;
  KDL::ChainIkSolverPos_NR_JL ik_;
};

class KdlLmaSolver final : public KdlSolver {
 public:
  KdlLmaSolver(const kinematics::RobotModel& model, const Chain& chain, double tolerance)
      : KdlSolver(model, chain, tolerance),
        // Unit weights: its eps then bounds the 6-D error norm, stricter than the bench's
        // per-component test (KDL's default weighs rotation by 0.01, which would stop 1e-3 rad
        // short of the tolerance). Default iteration limit (500) per call. LMA has no joint
        // limits: a solution outside them is not counted as solved.
        ik_(kdl_chain_, Eigen::Matrix<double, 6, 1>::Ones(), tolerance) {}

 private:
  int call(const KDL::JntArray& q_in, const KDL::Frame& X, KDL::JntArray& q_out) override {
    return ik_.CartToJnt(q_in, X, q_out);
  }
  KDL::ChainIkSolverPos_LMA ik_;
};

std::unique_ptr<Solver> make_solver(const std::string& name, const kinematics::RobotModel& model,
                                    const Chain& chain, double tolerance,
                                    kinematics::IkConfig config) {
  // The variants change only the strategy.
  if (name == "ours") return std::make_unique<OursSolver>(chain, config);
  if (name == "ours_dls_only" || name == "ours_slsqp_only") {
    config.strategy = name == "ours_dls_only" ? kinematics::IkStrategy::dls_only
                                              : kinematics::IkStrategy::slsqp_only;
    return std::make_unique<OursSolver>(chain, config);
  }
  if (name == "kdl_nr_jl") return std::make_unique<KdlNrJlSolver>(model, chain, tolerance);
  if (name == "kdl_lma") return std::make_unique<KdlLmaSolver>(model, chain, tolerance);
  throw CLI::ValidationError(
      "--solvers", "unknown solver '" + name +
                       "' (valid: ours, ours_dls_only, ours_slsqp_only, kdl_nr_jl, kdl_lma)");
}

// ---- inputs ------------------------------------------------------------------------------

JointVector uniform_configuration(const Chain& chain, kinematics::IkRandom& random) {
  JointVector q(chain.dof());
  for (int i = 0; i < chain.dof(); ++i) {
    const auto& l = chain.limits()[static_cast<std::size_t>(i)];
    q[i] = random.uniform(l.lower, l.upper);
  }
  return q;
}

// Tracking workloads. Each path is FK of a smooth random joint path (so every target is
// reachable, and the end effector moves smoothly): per joint a sum of three sines of random
// amplitude, frequency and phase about a centre, inside the tracking margins, no faster than
// a fraction of the joint's velocity limit.
//  - teleop: an operator working in one region: random centres in the middle half of each
//    range, amplitudes 15-40 % of the half-range, joint speeds <= 1/4 of the limits. Every
//    4th path is centred on the wrist singularity (arm_*_6_joint = 0), every 4th + 1 swings
//    the elbow between 0.02 and 0.58 rad (arm_*_4_joint). That was meant to stop short of
//    the straight arm, but TIAGo's straight arm is not at 0: the links' offsets put it at
//    0.02-0.18 rad, moving with the other joints (docs/ik-experiments.md), so these paths pass
//    through it. Keeping them as they are keeps the benchmark as hard as its published figures; a
//    floor above the straight arm would remove 40 % of the near-singular steps.
//  - sweep: a stress test: every joint sweeps 40-100 % of its range about mid-range at up
//    to 1/2 of its velocity limit, constantly crossing singularities and nearing limits.
// The bench counts the path steps that are near-singular (κ(J) > 100).
std::vector<JointVector> joint_path(const Chain& chain, const kinematics::IkConfig& config,
                                    int steps, PathStyle style, int index, std::uint64_t seed) {
  kinematics::IkRandom random(seed);
  const int n = chain.dof();
  struct Wave {
    double amplitude, frequency, phase;
  };
  const double speed_fraction = style == PathStyle::teleop ? 0.25 : 0.5;
  const auto named = [&](int i, std::string_view suffix) {
    return chain.joint_names()[static_cast<std::size_t>(i)].ends_with(suffix);
  };
  std::vector<std::array<Wave, 3>> waves(static_cast<std::size_t>(n));
  std::vector<double> centre(static_cast<std::size_t>(n)), half(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const auto& l = chain.limits()[k];
    const bool prismatic = chain.segments()[k].type == kinematics::JointType::prismatic;
    const double margin =
        (prismatic ? config.teleop.prismatic_limit_margin : config.teleop.limit_margin) * 1.5;
    const double lo = l.lower + margin;
    const double hi = l.upper - margin;
    const double range_half = 0.5 * (hi - lo);
    if (style == PathStyle::sweep) {
      centre[k] = 0.5 * (lo + hi);
      half[k] = range_half * random.uniform(0.4, 1.0);
    } else {
      centre[k] = random.uniform(lo + 0.5 * range_half, hi - 0.5 * range_half);
      half[k] = range_half * random.uniform(0.15, 0.4);
      if (index % 4 == 0 && named(i, "_6_joint")) centre[k] = 0.0;
      if (index % 4 == 1 && named(i, "_4_joint")) {
        centre[k] = 0.3;
        half[k] = 0.28;
      }
    }
    double amplitude_sum = 0.0;
    double rate = 0.0;  // peak |ds/dt| of the normalised wave, per Hz scale
    for (Wave& w : waves[k]) {
      w = {random.uniform(0.2, 1.0), random.uniform(0.02, 0.25),
           random.uniform(0.0, 2.0 * 3.141592653589793)};
      amplitude_sum += w.amplitude;
      rate += w.amplitude * 2.0 * 3.141592653589793 * w.frequency;
    }
    const double peak_speed = half[k] * rate / amplitude_sum;
    const double speed_cap = speed_fraction * l.velocity;
    for (Wave& w : waves[k]) {
      w.amplitude /= amplitude_sum;
      if (peak_speed > speed_cap) w.frequency *= speed_cap / peak_speed;
    }
  }
  std::vector<JointVector> path(static_cast<std::size_t>(steps) + 1, JointVector(n));
  for (int s = 0; s <= steps; ++s) {
    const double t = s * kTrackingDt;
    for (int i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      double value = 0.0;
      for (const Wave& w : waves[k]) {
        value += w.amplitude * std::sin(2.0 * 3.141592653589793 * w.frequency * t + w.phase);
      }
      path[static_cast<std::size_t>(s)][i] = centre[k] + half[k] * value;
    }
  }
  return path;
}

// ---- measurement -------------------------------------------------------------------------

// Time of this thread on a CPU: unlike the wall clock it leaves out time the thread spent
// preempted, which on this shared machine dominates the worst cases.
double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Timings {
  std::vector<double> ms;
  double max_cpu_ms = 0.0;
  int solved = 0;
  int count = 0;
  double max_jump = 0.0;
  int jumps = 0;
  int over_velocity = 0;  // steps in which some joint moved faster than its velocity limit
};

// Times one call: wall clock inside, the thread's CPU clock outside (it costs more to read).
template <class Fn>
double timed_call(Fn&& fn, Timings& t) {
  const double cpu0 = thread_cpu_s();
  const double t0 = now_s();
  fn();
  const double ms = (now_s() - t0) * 1e3;
  t.max_cpu_ms = std::max(t.max_cpu_ms, (thread_cpu_s() - cpu0) * 1e3);
  return ms;
}

nlohmann::json oneshot_json(const Timings& t) {
  double total = 0.0;
  for (const double x : t.ms) total += x;
  return {{"solve_rate", static_cast<double>(t.solved) / t.count},
          {"mean_ms", total / t.count},
          {"p50_ms", median(t.ms)},
          {"p99_ms", quantile(t.ms, 0.99)},
          {"max_ms", *std::max_element(t.ms.begin(), t.ms.end())},
          {"max_cpu_ms", t.max_cpu_ms},
          {"samples", t.count}};
}

nlohmann::json tracking_json(const Timings& t) {
  return {{"solve_rate", static_cast<double>(t.solved) / t.count},
          {"p50_ms", median(t.ms)},
          {"p99_ms", quantile(t.ms, 0.99)},
          {"max_ms", *std::max_element(t.ms.begin(), t.ms.end())},
          {"max_cpu_ms", t.max_cpu_ms},
          {"max_step_jump_rad", t.max_jump},
          {"jumps_over_0_1rad", t.jumps},
          {"steps_over_velocity_limit", t.over_velocity},
          {"steps", t.count}};
}

// Progress on stderr: a percentage redrawn in place on a terminal, one line per phase
// (with its duration) otherwise.
class Progress {
 public:
  Progress(std::string label, int total)
      : label_(std::move(label)), total_(total), start_(now_s()), tty_(isatty(STDERR_FILENO)) {}
  void update(int done) {
    const int percent = total_ > 0 ? 100 * done / total_ : 100;
    // The last update always reports (with 20 paths, 95 % would otherwise skip 100 %).
    if (finished_ || (percent < next_ && percent < 100)) return;
    next_ = percent + 10;
    if (tty_) std::fprintf(stderr, "\r  %-40s %3d%%", label_.c_str(), percent);
    if (percent >= 100) {
      std::fprintf(stderr, "%s  %-40s done in %.1f s\n", tty_ ? "\r" : "", label_.c_str(),
                   now_s() - start_);
      finished_ = true;
    }
  }

 private:
  std::string label_;
  int total_;
  double start_;
  bool tty_;
  int next_ = 0;
  bool finished_ = false;
};

Timings run_oneshot(Solver& solver, const Chain& chain, const std::vector<Pose>& targets,
                    const IkBenchOptions& options, const std::string& label) {
  Timings t;
  const JointVector seed = chain.mid_range();
  const double timeout_s = options.timeout_ms * 1e-3;
  JointVector q(chain.dof());
  Progress progress(label, static_cast<int>(targets.size()));
  for (const Pose& X_RG : targets) {
    double ms = timed_call([&] { solver.solve(X_RG, seed, timeout_s, q); }, t);
    const bool ok = reaches(chain, X_RG, q, options.tolerance);
    if (!ok) ms = std::max(ms, options.timeout_ms);  // a failure counts the full timeout
    t.ms.push_back(ms);
    t.solved += ok ? 1 : 0;
    progress.update(++t.count);
  }
  return t;
}

Timings run_tracking(Solver& solver, const Chain& chain,
                     const std::vector<std::vector<JointVector>>& paths,
                     const IkBenchOptions& options, const std::string& label) {
  Timings t;
  const double timeout_s = options.timeout_ms * 1e-3;
  JointVector q(chain.dof());
  Progress progress(label, static_cast<int>(paths.size()));
  int done = 0;
  int misses_shown = 0;
  for (const auto& path : paths) {
    JointVector previous = path.front();
    for (std::size_t s = 1; s < path.size(); ++s) {
      Pose X_RG;
      chain.forward(path[s], X_RG);
      t.ms.push_back(timed_call([&] { solver.track(X_RG, previous, timeout_s, q); }, t));
      const bool reached = reaches(chain, X_RG, q, options.tolerance);
      t.solved += reached ? 1 : 0;
      if (!reached && misses_shown < options.show_misses) {
        // Diagnostics (stderr): where the solver is against the path that made the target.
        ++misses_shown;
        Pose X;
        chain.forward(q, X);
        std::ostringstream line;
        line << label << " path " << done << " step " << s << " " << solver.last_status() << " err "
             << kinematics::pose_error(X_RG, X).max_component() << "\n   path q "
             << path[s].transpose() << "\n   ours q " << q.transpose() << "\n";
        std::fputs(line.str().c_str(), stderr);
      }
      const double jump = (q - previous).cwiseAbs().maxCoeff();
      t.max_jump = std::max(t.max_jump, jump);
      t.jumps += jump > kFlipThreshold ? 1 : 0;
      bool too_fast = false;
      for (int i = 0; i < chain.dof(); ++i) {
        const double limit = chain.limits()[static_cast<std::size_t>(i)].velocity * kTrackingDt;
        too_fast |= std::abs(q[i] - previous[i]) > limit * (1.0 + 1e-9);
      }
      t.over_velocity += too_fast ? 1 : 0;
      ++t.count;
      previous = q;
    }
    progress.update(++done);
  }
  return t;
}

// What the tracking paths ask for: end-effector speeds and how much of the time they spend
// near a singularity (κ(J) > 100; at mid-range κ ≈ 20, MoveIt Servo halts at 30).
nlohmann::json describe_paths(const Chain& chain,
                              const std::vector<std::vector<JointVector>>& paths) {
  std::vector<double> speed, turn;
  int near_singular = 0;
  Pose X_prev, X;
  kinematics::Jacobian J;
  for (const auto& path : paths) {
    chain.forward(path.front(), X_prev);
    for (std::size_t s = 1; s < path.size(); ++s) {
      chain.forward_and_jacobian(path[s], X, J);
      speed.push_back((X.translation() - X_prev.translation()).norm() / kTrackingDt);
      turn.push_back(kinematics::pose_error(X, X_prev).orientation_norm() / kTrackingDt);
      near_singular += kinematics::manipulability(J).condition > 100.0 ? 1 : 0;
      X_prev = X;
    }
  }
  return {{"ee_speed_p50_m_s", median(speed)},
          {"ee_speed_max_m_s", quantile(speed, 1.0)},
          {"ee_turn_rate_p50_rad_s", median(turn)},
          {"ee_turn_rate_max_rad_s", quantile(turn, 1.0)},
          {"near_singular_steps", near_singular}};
}

void print_row(const std::string& solver, const nlohmann::json& r, bool tracking) {
  const double rate = 100.0 * r["solve_rate"].get<double>();
  if (tracking) {
    std::printf(
        "    %-10s solve %7.3f%%  p50 %7.4f  p99 %7.4f  max %6.3f ms (cpu %6.3f)"
        "  max jump %6.3f rad  jumps>0.1 %d  over v-limit %d\n",
        solver.c_str(), rate, r["p50_ms"].get<double>(), r["p99_ms"].get<double>(),
        r["max_ms"].get<double>(), r["max_cpu_ms"].get<double>(),
        r["max_step_jump_rad"].get<double>(), r["jumps_over_0_1rad"].get<int>(),
        r["steps_over_velocity_limit"].get<int>());
    if (r.contains("statuses"))
      std::printf("               statuses %s\n", r["statuses"].dump().c_str());
  } else {
    std::printf(
        "    %-10s solve %7.3f%%  mean %7.4f  p50 %7.4f  p99 %7.4f  max %6.3f ms (cpu %6.3f)\n",
        solver.c_str(), rate, r["mean_ms"].get<double>(), r["p50_ms"].get<double>(),
        r["p99_ms"].get<double>(), r["max_ms"].get<double>(), r["max_cpu_ms"].get<double>());
  }
}

void run_ik_bench(const IkBenchOptions& options) {
  const auto model = kinematics::RobotModel::from_urdf_file(options.urdf);
  const std::vector<std::string> chains =
      options.chains == "all" ? kIkChains : split(options.chains);
  const std::vector<std::string> solvers = split(options.solvers);
  // Ours runs with the defaults, or with the `ik` section of --config.
  const kinematics::IkConfig ik_config = options.config.empty()
                                             ? kinematics::IkConfig{}
                                             : config::load<config::AppConfig>(options.config).ik;

  nlohmann::json out;
  out["oneshot"] = nlohmann::json::object();
  out["tracking"] = nlohmann::json::object();
  for (const std::string& chain_name : chains) {
    const Chain chain = kinematics::named_chain(model, chain_name);
    std::vector<std::unique_ptr<Solver>> instances;
    for (const std::string& s : solvers) {
      instances.push_back(make_solver(s, model, chain, options.tolerance, ik_config));
    }
    if (!options.skip_oneshot) {
      kinematics::IkRandom random(static_cast<std::uint64_t>(options.seed));
      std::vector<Pose> targets;
      for (int i = 0; i < options.samples; ++i) {
        Pose X;
        chain.forward(uniform_configuration(chain, random), X);
        targets.push_back(X);
      }
      for (std::size_t s = 0; s < solvers.size(); ++s) {
        const Timings t = run_oneshot(*instances[s], chain, targets, options,
                                      "one-shot " + chain_name + " " + solvers[s]);
        out["oneshot"][chain_name][solvers[s]] = oneshot_json(t);
      }
    }
    if (!options.skip_tracking) {
      std::vector<std::vector<JointVector>> paths;
      for (int p = 0; p < options.paths; ++p) {
        paths.push_back(joint_path(
            chain, kinematics::IkConfig{}, options.steps, options.path_style, p,
            static_cast<std::uint64_t>(options.seed) * 1000 + static_cast<std::uint64_t>(p)));
      }
      for (std::size_t s = 0; s < solvers.size(); ++s) {
        const Timings t = run_tracking(*instances[s], chain, paths, options,
                                       "tracking " + chain_name + " " + solvers[s]);
        nlohmann::json result = tracking_json(t);
        result.update(instances[s]->tracking_details());
        out["tracking"][chain_name][solvers[s]] = result;
      }
      out["tracking"][chain_name]["paths"] = describe_paths(chain, paths);
    }
  }
  out["settings"] = {{"samples", options.samples},
                     {"paths", options.paths},
                     {"steps", options.steps},
                     {"paths_style", options.path_style == PathStyle::teleop ? "teleop" : "sweep"},
                     {"rate_hz", 1.0 / kTrackingDt},
                     {"timeout_ms", options.timeout_ms},
                     {"tolerance", options.tolerance},
                     {"seed", options.seed},
                     {"ours_tracking_budget",
                      {{"max_iterations", ik_config.teleop.max_iterations},
                       {"timeout_ms", ik_config.teleop.timeout * 1e3}}}};
  if (options.json) {
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::printf(
      "IK one-shot: %d configurations uniform within limits -> FK -> IK from mid-range,"
      " tol %g, timeout %g ms (failures at the timeout)\n",
      options.samples, options.tolerance, options.timeout_ms);
  for (const std::string& chain_name : options.skip_oneshot ? std::vector<std::string>{} : chains) {
    std::printf("  %s\n", chain_name.c_str());
    for (const std::string& s : solvers) print_row(s, out["oneshot"][chain_name][s], false);
  }
  std::printf(
      "IK tracking: %d %s paths x %d steps at %g Hz, seeded by the previous solution "
      "(ours: budget %d iterations / %g ms; KDL: timeout %g ms)\n",
      options.paths, options.path_style == PathStyle::teleop ? "teleop" : "sweep", options.steps,
      1.0 / kTrackingDt, ik_config.teleop.max_iterations, ik_config.teleop.timeout * 1e3,
      options.timeout_ms);
  for (const std::string& chain_name :
       options.skip_tracking ? std::vector<std::string>{} : chains) {
    const nlohmann::json& results = out["tracking"][chain_name];
    const nlohmann::json& paths = results["paths"];
    std::printf(
        "  %s (end effector p50 %.2f / max %.2f m/s, %.2f / %.2f rad/s; %d steps near "
        "singular)\n",
        chain_name.c_str(), paths["ee_speed_p50_m_s"].get<double>(),
        paths["ee_speed_max_m_s"].get<double>(), paths["ee_turn_rate_p50_rad_s"].get<double>(),
        paths["ee_turn_rate_max_rad_s"].get<double>(), paths["near_singular_steps"].get<int>());
    for (const std::string& s : solvers) print_row(s, results[s], true);
  }
}

}  // namespace

void add_ik_bench(CLI::App& bench) {
  auto options = std::make_shared<IkBenchOptions>();
  auto* cmd = bench.add_subcommand(
      "ik", "Arm IK, one-shot (TRAC-IK method) and tracking: ours vs KDL NR_JL and LMA");
  cmd->add_option("--chain", options->chains,
                  "Named chain(s), comma-separated, or 'all' (right/left arm, grasp, body)")
      ->capture_default_str();
  cmd->add_option("--samples", options->samples, "One-shot configurations per chain")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  cmd->add_option("--paths", options->paths, "Tracking paths per chain")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  cmd->add_option("--steps", options->steps, "Steps per tracking path (100 Hz)")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_option("--paths-style", options->path_style,
                  "Tracking workload: teleop (one working region, some singular crossings) or "
                  "sweep (every joint across its range: a stress test)")
      ->transform(
          CLI::CheckedTransformer(std::map<std::string, PathStyle>{{"teleop", PathStyle::teleop},
                                                                   {"sweep", PathStyle::sweep}},
                                  CLI::ignore_case));
  cmd->add_option("--timeout-ms", options->timeout_ms, "One-shot timeout; KDL's tracking timeout")
      ->check(CLI::Range(0.001, 10000.0))
      ->capture_default_str();
  cmd->add_option("--solvers", options->solvers,
                  "Comma-separated: ours, kdl_nr_jl, kdl_lma; also ours_dls_only and "
                  "ours_slsqp_only (ours with one one-shot strategy)")
      ->capture_default_str();
  cmd->add_option("--seed", options->seed, "Seed of the targets and paths")
      ->check(CLI::Range(0, 1000000))
      ->capture_default_str();
  cmd->add_option("--urdf", options->urdf, "Robot model")->capture_default_str();
  cmd->add_option("--config", options->config,
                  "Configuration YAML (as config/default.yaml); its `ik` section configures ours "
                  "(default: the built-in defaults)")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--skip-oneshot", options->skip_oneshot, "Run the tracking test only");
  cmd->add_flag("--skip-tracking", options->skip_tracking, "Run the one-shot test only");
  cmd->add_option("--show-misses", options->show_misses,
                  "Diagnostics on stderr: the first N unsolved tracking steps per chain and "
                  "solver, with the path's joints and the solver's")
      ->check(CLI::Range(0, 1000000));
  cmd->add_flag("--json", options->json,
                "Print JSON: {oneshot: {chain: {solver: {...}}}, tracking: {...}, settings}");
  cmd->callback([options] { run_ik_bench(*options); });
}

}  // namespace bodyfollow::bench
