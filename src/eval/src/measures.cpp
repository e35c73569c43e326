#include "bodyfollow/eval/measures.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "bodyfollow/kinematics/named_chains.hpp"

namespace bodyfollow::eval {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double distance(const core::Vec3& a, const core::Vec3& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                   (a.z - b.z) * (a.z - b.z));
}

bool is_coupling_rule(core::Rule rule) {
  return rule >= core::Rule::eq2_head_tilt && rule <= core::Rule::eq7_conflict;
}

void add(DirectionSeconds& s, Direction d, double dt) {
  s[static_cast<std::size_t>(d)] += dt;
}

// Which direction one scalar command drove this tick, and through which interface.
void attribute(const core::CommandExplanation& why, double command, Direction positive,
               Direction negative, double dt, Measures& m) {
  if (command == 0.0) return;
  const Direction d = command > 0.0 ? positive : negative;
  if (is_coupling_rule(why.rule)) add(m.coupled, d, dt);
  if (why.rule == core::Rule::touchpad) add(m.touchpad, d, dt);
}

void count_press(const core::PressEvent& e, PressCounts& c) {
  ++c.total;
  ++c.by_button[core::index(e.side)][static_cast<std::size_t>(e.button)];
  if (e.button != core::Button::touchpad) return;
  using core::PadDirection;
  const PadDirection d = e.direction;
  const bool up =
      d == PadDirection::up || d == PadDirection::up_left || d == PadDirection::up_right;
  const bool down =
      d == PadDirection::down || d == PadDirection::down_left || d == PadDirection::down_right;
  const bool sideways = d != PadDirection::none && d != PadDirection::up && d != PadDirection::down;
  auto bump = [&](Direction dir) { ++c.by_direction[static_cast<std::size_t>(dir)]; };
  if (e.side == core::Side::left) {  // base translation pad
    if (up) bump(Direction::F);
    if (down) bump(Direction::B);
    if (sideways) bump(Direction::S);
  } else {  // torso (vertical) and rotation (horizontal) pad
    if (up) bump(Direction::U);
    if (down) bump(Direction::D);
    if (sideways) bump(Direction::R);
  }
}

}  // namespace

ArmModel::ArmModel(const kinematics::RobotModel& model)
    : chains_{kinematics::named_chain(model, "left_arm"),
              kinematics::named_chain(model, "right_arm")} {}

double ArmModel::condition(core::Side side, const core::ArmJoints& q) const {
  const kinematics::Chain& chain = chains_[core::index(side)];
  Eigen::VectorXd qv(chain.dof());
  for (int i = 0; i < chain.dof(); ++i) qv[i] = q[static_cast<std::size_t>(i)];
  kinematics::Pose X;
  kinematics::Jacobian J(6, chain.dof());
  chain.forward_and_jacobian(qv, X, J);
  return kinematics::manipulability(J).condition;
}

bool ArmModel::near_limit(core::Side side, const core::ArmJoints& q, double margin) const {
  const kinematics::Chain& chain = chains_[core::index(side)];
  for (int i = 0; i < chain.dof(); ++i) {
    if (chain.segments()[static_cast<std::size_t>(i)].type == kinematics::JointType::continuous) {
      continue;
    }
    const kinematics::JointLimits& lim = chain.limits()[static_cast<std::size_t>(i)];
    const double qi = q[static_cast<std::size_t>(i)];
    if (qi - lim.lower <= margin || lim.upper - qi <= margin) return true;
  }
  return false;
}

Measures compute_measures(const SessionMeta& meta, std::span<const TickRecord> records,
                          const config::MeasuresConfig& config, const ArmModel& arms) {
  Measures m;
  m.ticks = records.size();
  m.completion_time = kNaN;
  if (records.empty()) return m;
  const double t0 = records.front().t;
  m.duration = records.back().t - t0;

  std::array<bool, core::kSideCount> was_near_limit{};
  std::array<bool, core::kSideCount> was_singular{};
  for (std::size_t k = 0; k < records.size(); ++k) {
    const TickRecord& r = records[k];
    // Each tick owns the interval until the next tick; the last owns none.
    const double dt = k + 1 < records.size() ? records[k + 1].t - r.t : 0.0;

    for (const core::PressEvent& e : r.result.presses.view()) count_press(e, m.presses);

    for (const core::Side side : core::kSides) {
      const std::size_t s = core::index(side);
      const core::ArmJoints& q = r.robot.arms[s].q;
      const bool near = arms.near_limit(side, q, config.joint_limit_margin);
      const double kappa = arms.condition(side, q);
      const bool singular = !(kappa <= config.singularity_condition);  // +inf and NaN count
      if (near && !was_near_limit[s]) ++m.arms[s].joint_limit_events;
      if (singular && !was_singular[s]) ++m.arms[s].singularity_events;
      was_near_limit[s] = near;
      was_singular[s] = singular;
      if (!(kappa <= m.arms[s].max_condition)) m.arms[s].max_condition = kappa;
    }

    if (r.result.status == core::StepStatus::ok) {
      const core::Explanation& why = r.result.explanation;
      const core::Commands& c = r.result.commands;
      // The baseline torso moves in steps on the press edge; while the pad holds the channel
      // its direction is the pad's (the cause's signal).
      const double torso = why.torso.rule == core::Rule::touchpad
                               ? (why.torso.blocked ? 0.0 : why.torso.cause.signal)
                               : c.torso.velocity;
      attribute(why.torso, torso, Direction::U, Direction::D, dt, m);
      attribute(why.base_vx, c.base.vx, Direction::F, Direction::B, dt, m);
      attribute(why.base_vy, c.base.vy, Direction::S, Direction::S, dt, m);
      attribute(why.base_wz, c.base.wz, Direction::R, Direction::R, dt, m);
    }

    for (const TaskEvent& e : r.scene.event_view()) {
      if (e.kind == TaskEventKind::task_complete && !m.completed) {
        m.completed = true;
        m.completion_time = r.t - t0;
      }
      if (e.kind != TaskEventKind::grasp && e.kind != TaskEventKind::place) continue;
      ManipulationAction a{e.kind, e.arm, e.object, r.t - t0, kNaN, kNaN};
      const std::size_t arm = core::index(e.arm);
      auto target_at = [&](std::size_t j) -> std::optional<core::Vec3> {
        if (e.kind == TaskEventKind::grasp) {
          if (e.object >= records[j].scene.object_count) return std::nullopt;
          return records[j].scene.p_W_O[e.object];
        }
        if (e.object >= meta.objects.size()) return std::nullopt;
        return meta.objects[e.object].target_centre;
      };
      auto inside = [&](std::size_t j) {
        const auto target = target_at(j);
        return target &&
               distance(records[j].scene.p_W_EE[arm], *target) <= config.manipulation_region_radius;
      };
      if (inside(k)) {
        std::size_t j = k;
        while (j > 0 && inside(j - 1)) --j;
        a.t_enter = records[j].t - t0;
        a.duration = r.t - records[j].t;
      }
      m.actions.push_back(a);
    }
  }
  return m;
}

std::vector<std::pair<std::string, std::string>> summary_columns(const Measures& m) {
  std::vector<std::pair<std::string, std::string>> out;
  auto num = [&](const std::string& name, double v) {
    char buf[32];
    if (std::isnan(v)) {
      std::snprintf(buf, sizeof buf, "NaN");
    } else if (std::isinf(v)) {
      std::snprintf(buf, sizeof buf, v > 0 ? "Inf" : "-Inf");
    } else {
      std::snprintf(buf, sizeof buf, "%.6g", v);
    }
    out.emplace_back(name, buf);
  };
  auto count = [&](const std::string& name, long long v) {
    out.emplace_back(name, std::to_string(v));
  };
  count("ticks", static_cast<long long>(m.ticks));
  num("duration_s", m.duration);
  count("completed", m.completed ? 1 : 0);
  num("completion_time_s", m.completion_time);
  for (const TaskEventKind kind : {TaskEventKind::grasp, TaskEventKind::place}) {
    const std::string name = kind == TaskEventKind::grasp ? "grasp" : "place";
    int n = 0;
    int timed = 0;
    double sum = 0.0;
    for (const ManipulationAction& a : m.actions) {
      if (a.kind != kind) continue;
      ++n;
      if (!std::isnan(a.duration)) {
        ++timed;
        sum += a.duration;
      }
    }
    count(name + "s", n);
    num("mean_" + name + "_time_s", timed > 0 ? sum / timed : kNaN);
  }
  count("presses_total", m.presses.total);
  constexpr std::array<const char*, 4> buttons{"grip", "menu", "trigger", "touchpad"};
  constexpr std::array<const char*, 2> sides{"left", "right"};
  for (std::size_t s = 0; s < 2; ++s) {
    for (std::size_t b = 0; b < buttons.size(); ++b) {
      count(std::string("presses_") + sides[s] + "_" + buttons[b], m.presses.by_button[s][b]);
    }
  }
  for (std::size_t d = 0; d < kDirectionCount; ++d) {
    count(std::string("presses_touchpad_") + kDirectionNames[d], m.presses.by_direction[d]);
  }
  for (std::size_t s = 0; s < 2; ++s) {
    count(std::string(sides[s]) + "_joint_limit_events", m.arms[s].joint_limit_events);
    count(std::string(sides[s]) + "_singularity_events", m.arms[s].singularity_events);
    num(std::string(sides[s]) + "_max_condition", m.arms[s].max_condition);
  }
  for (std::size_t d = 0; d < kDirectionCount; ++d) {
    num(std::string("coupled_") + kDirectionNames[d] + "_s", m.coupled[d]);
  }
  for (std::size_t d = 0; d < kDirectionCount; ++d) {
    num(std::string("touchpad_") + kDirectionNames[d] + "_s", m.touchpad[d]);
  }
  return out;
}

}  // namespace bodyfollow::eval
