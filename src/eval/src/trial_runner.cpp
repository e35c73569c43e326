#include "bodyfollow/eval/trial_runner.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <span>
#include <stdexcept>

#include "bodyfollow/eval/session_log.hpp"
#include "bodyfollow/eval/sim_recording.hpp"
#include "bodyfollow/eval/trial_runner_loop.hpp"
#include "bodyfollow/kinematics/named_chains.hpp"
#include "bodyfollow/sim/safety_world_builder.hpp"

namespace bodyfollow::eval {
namespace {

// After the last object the participant waits this long for the task monitor to see it
// settle in its target (placed needs settle_time at rest).
constexpr double kSettleWait = 3.0;  // s

double sum(const DirectionSeconds& s) {
  double total = 0.0;
  for (const double v : s) total += v;
  return total;
}

std::string scene_checked(const TrialSpec& spec) {
  for (const char* name : sim::kSceneNames) {
    if (spec.scene == name) return spec.scene;
  }
  throw std::runtime_error("unknown scene '" + spec.scene + "'");
}

}  // namespace

core::ChannelModes interface_modes(const std::string& interface) {
  if (interface == "baseline") return core::all_channels(core::ChannelMode::baseline);
  if (interface == "coupled" || interface == "choice") {
    return core::all_channels(core::ChannelMode::coupled);
  }
  throw std::runtime_error("unknown interface '" + interface + "' (baseline, coupled or choice)");
}

// Each arm's grasp frame at the home joints (arms.home), in B with the torso at 0.
std::array<core::Vec3, 2> home_hands(const kinematics::RobotModel& model,
                                     const core::ArmJoints& home) {
  std::array<core::Vec3, 2> out{};
  for (const core::Side side : {core::Side::left, core::Side::right}) {
    const kinematics::Chain chain = kinematics::named_chain(model, side, "body");
    Eigen::VectorXd q = Eigen::VectorXd::Zero(chain.dof());
    for (std::size_t j = 0; j < home.size(); ++j) q[static_cast<int>(j) + 1] = home[j];
    kinematics::Pose X;
    chain.forward(q, X);
    const Eigen::Vector3d p = X.translation();
    out[core::index(side)] = {p.x(), p.y(), p.z()};
  }
  return out;
}

struct TrialLoop::State {
  explicit State(const TrialSpec& s)
      : spec(s),
        scene(sim::load_scene_description(sim::scene_yaml_path(s.data_dir, scene_checked(s)))),
        model(kinematics::RobotModel::from_urdf_file(s.data_dir / s.config.robot.urdf)),
        config(s.config) {
    config.controller.modes = interface_modes(spec.interface);
    sim::SimConfig sim_config;
    sim_config.seed = spec.seed;
    sim_config.initial_base = scene.robot_start;
    robot = std::make_unique<sim::MujocoRobot>(sim::scene_mjcf_path(spec.data_dir, spec.scene),
                                               sim_config);
    session = std::make_unique<session::Session>(config, model, *robot);
    world = std::make_unique<sim::SafetyWorldBuilder>(scene, model, *robot);
    monitor = std::make_unique<sim::TaskMonitor>(robot->model(), scene);
    participant = std::make_unique<SimulatedParticipant>(
        scene_tasks(scene, robot->model()), spec.interface, spec.profile, config.controller,
        session->period(), spec.seed);
    participant->set_furniture(furniture_footprints(scene));
    participant->set_home_hands(home_hands(model, config.controller.arms.home));
    char name[16];
    std::snprintf(name, sizeof name, "sim-%02d", spec.participant);
    meta = sim_session_meta(scene, config, name, spec.interface, spec.seed);
    if (std::filesystem::exists(spec.log_path)) {
      throw std::runtime_error("session log " + spec.log_path.string() + " exists");
    }
    if (spec.log_path.has_parent_path()) {
      std::filesystem::create_directories(spec.log_path.parent_path());
    }
    log = std::make_unique<SessionWriter>(spec.log_path, meta);
    placed.assign(scene.objects.size(), false);
    for (std::size_t i = 0; i < monitor->object_count(); ++i) {
      object_points[i] = monitor->object_points(i);
    }
    start = session->time();
    subtask_start = 0.0;
  }

  void write_record() {
    fill_tick_record(*tick, *monitor, record);
    // Headless runs outpace the writer thread: wait for it rather than drop (a dropped
    // record would make the log depend on thread timing).
    if (!log->write(record)) {
      log->flush();
      if (!log->write(record)) throw std::runtime_error("session log: record refused");
    }
  }

  void note_subtasks(double t) {
    while (handled < participant->current() && handled < participant->plan().size()) {
      const ObjectTask& task = participant->plan()[handled];
      SubtaskResult r;
      r.object = task.object;
      r.target = task.target.name;
      r.start_s = subtask_start;
      r.end_s = t;
      subtasks.push_back(r);
      subtask_start = t;
      ++handled;
    }
  }

  TrialSpec spec;
  sim::SceneDescription scene;
  kinematics::RobotModel model;
  config::AppConfig config;
  std::unique_ptr<sim::MujocoRobot> robot;
  std::unique_ptr<session::Session> session;
  std::unique_ptr<sim::SafetyWorldBuilder> world;
  std::unique_ptr<sim::TaskMonitor> monitor;
  std::unique_ptr<SimulatedParticipant> participant;
  std::unique_ptr<SessionWriter> log;
  SessionMeta meta;
  TickRecord record;
  const session::SessionTick* tick = nullptr;
  std::vector<std::uint8_t> placed;  // per scene object
  // Per scene object, its cloth particles in the monitor (which never moves them).
  std::array<std::span<const sim::Vec3>, sim::TaskMonitor::kMaxObjects> object_points{};
  std::vector<SubtaskResult> subtasks;
  std::size_t handled = 0;
  double start = 0.0;
  double subtask_start = 0.0;
  double finished_at = -1.0;  // s when the participant finished its plan
  double complete_at = -1.0;
  std::string failure;
  bool ended = false;
  std::chrono::steady_clock::time_point wall_start = std::chrono::steady_clock::now();
};

TrialLoop::TrialLoop(const TrialSpec& spec) : s_(std::make_unique<State>(spec)) {}
TrialLoop::~TrialLoop() = default;

bool TrialLoop::step() {
  State& s = *s_;
  if (s.ended) return false;
  ParticipantView view;
  view.t = s.session->time();
  view.robot = s.session->observe();
  view.object_centres = s.monitor->object_positions();
  view.object_axes = s.monitor->object_axes();
  view.object_points = {s.object_points.data(), s.monitor->object_count()};
  view.placed = s.placed;
  view.safety = s.tick != nullptr && s.tick->safety_applied ? &s.tick->safety : nullptr;
  if (s.tick != nullptr) {
    for (core::Side side : core::kSides) {
      view.arm_modes[core::index(side)] = s.tick->commands.arms[core::index(side)].mode;
    }
  }
  const ParticipantAction& action = s.participant->act(view);
  s.session->controller().set_modes(action.modes);
  const core::SafetyWorld& world = s.world->update();
  const double now = s.session->time();
  s.tick = &s.session->tick(action.input, world, core::InputTiming{true, now, now});
  s.monitor->update(s.robot->data(), s.robot->time());
  s.write_record();

  const double t = s.session->time() - s.start;
  for (const sim::TaskEvent& event : s.monitor->events()) {
    if (event.kind == sim::TaskEventKind::placed) {
      s.placed[static_cast<std::size_t>(event.object)] = 1;
    }
    // A release the participant did not mean (not while opening the hand over the target).
    if (event.kind == sim::TaskEventKind::released && s.failure.empty()) {
      const std::string_view activity = s.participant->activity();
      if (activity != "open" && activity != "back_off" && activity != "withdraw" &&
          activity != "home") {
        s.failure = "drop:" + s.scene.objects[static_cast<std::size_t>(event.object)].name +
                    " during " + std::string(activity);
      }
    }
    // A bottle fallen over: the person sees it fall, and the trial fails there (a tipped
    // bottle is not set upright again; docs/study-experiments.md has a participant who tried, and
    // why it was not kept). The task monitor does not count it placed either.
    if (event.kind == sim::TaskEventKind::knocked_over && s.failure.empty()) {
      s.failure = "knocked_over:" + s.scene.objects[static_cast<std::size_t>(event.object)].name +
                  " during " + std::string(s.participant->activity());
    }
    if (event.kind == sim::TaskEventKind::task_complete && s.complete_at < 0.0) {
      s.complete_at = t;
    }
  }
  s.note_subtasks(t);
  if (s.monitor->task_complete()) {
    s.ended = true;
  } else if (!s.failure.empty()) {
    s.ended = true;
  } else if (!s.participant->failure().empty()) {
    s.failure = s.participant->failure();
    s.ended = true;
  } else if (s.participant->finished()) {
    if (s.finished_at < 0.0) s.finished_at = t;
    if (t - s.finished_at > kSettleWait) {
      s.failure = "gave_up:objects not in their targets";
      s.ended = true;
    }
  } else if (t >= s.spec.time_limit_s) {
    const std::size_t i = s.participant->current();
    s.failure = "time_out:" + s.participant->plan()[i].object + " " +
                std::string(s.participant->activity());
    s.ended = true;
  }
  return !s.ended;
}

TrialResult TrialLoop::finish() {
  State& s = *s_;
  TrialResult r;
  const double t_end = s.session->time() - s.start;
  // Objects not handled to the end: their subtask runs until the trial ended.
  if (s.handled < s.participant->plan().size()) {
    const std::size_t keep = s.handled;
    s.handled = keep;
    while (s.handled < s.participant->plan().size()) {
      const ObjectTask& task = s.participant->plan()[s.handled];
      SubtaskResult sub;
      sub.object = task.object;
      sub.target = task.target.name;
      sub.start_s = s.subtask_start;
      sub.end_s = t_end;
      s.subtasks.push_back(sub);
      s.subtask_start = t_end;
      ++s.handled;
    }
  }
  s.log->flush();
  const Session recorded = read_session(s.spec.log_path);
  const ArmModel arms(s.model);
  r.measures = compute_measures(s.meta, recorded.ticks, s.config.measures, arms);
  // Body motion per subtask: the measures of its slice of the log.
  std::size_t first = 0;
  for (std::size_t k = 0; k < s.subtasks.size(); ++k) {
    SubtaskResult& sub = s.subtasks[k];
    sub.completed = s.placed[s.participant->plan()[k].index] != 0;
    std::size_t last = first;
    while (last < recorded.ticks.size() &&
           recorded.ticks[last].t - recorded.ticks.front().t < sub.end_s - 1e-9) {
      ++last;
    }
    if (last > first) {
      const Measures part = compute_measures(
          s.meta, std::span(recorded.ticks).subspan(first, last - first), s.config.measures, arms);
      sub.coupled_time_s = sum(part.coupled);
      sub.touchpad_time_s = sum(part.touchpad);
    }
    first = last;
  }
  r.completed = s.monitor->task_complete();
  r.failure = r.completed ? std::string() : s.failure;
  if (!r.completed && r.failure.empty()) r.failure = "error:trial ended early";
  r.task_time_s = r.completed && s.complete_at >= 0.0 ? s.complete_at : t_end;
  r.sim_time_s = t_end;
  r.meta = s.meta;
  r.subtasks = std::move(s.subtasks);
  r.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - s.wall_start).count();
  return r;
}

const session::SessionTick& TrialLoop::last_tick() const {
  return s_->session->last();
}
const SimulatedParticipant& TrialLoop::participant() const {
  return *s_->participant;
}
sim::MujocoRobot& TrialLoop::robot() {
  return *s_->robot;
}
const kinematics::RobotModel& TrialLoop::model() const {
  return s_->model;
}
const sim::SceneDescription& TrialLoop::scene() const {
  return s_->scene;
}
const sim::TaskMonitor& TrialLoop::monitor() const {
  return *s_->monitor;
}
double TrialLoop::elapsed() const {
  return s_->session->time() - s_->start;
}

TrialResult run_trial(const TrialSpec& spec) {
  TrialLoop loop(spec);
  std::string error;
  try {
    while (loop.step()) {
    }
  } catch (const std::exception& e) {
    error = e.what();
  }
  TrialResult result = loop.finish();
  if (!error.empty()) {
    std::replace(error.begin(), error.end(), ',', ';');
    result.completed = false;
    result.failure = "error:" + error;
  }
  return result;
}

}  // namespace bodyfollow::eval
