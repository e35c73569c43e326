// `bodyfollow bench study`: how much faster than real time one trial of each study task runs
// end to end (MuJoCo physics, lasers, the guarded session loop, both arms' IK, the simulated
// participant and the session log; no rendering), the study's pace on one core. Goal >= 20x.
// Measured as simulated seconds per wall second and per CPU second of the process.
#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bodyfollow/bench/bench.hpp"
#include "bodyfollow/eval/participant_profile.hpp"
#include "bodyfollow/eval/study_protocol.hpp"
#include "bodyfollow/eval/trial_runner.hpp"
#include "data_paths.hpp"

namespace bodyfollow::bench {
namespace {

struct StudyBenchOptions {
  std::uint64_t seed = 1;
  bool json = false;
  bool baseline = false;
};

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct TrialFigures {
  eval::TrialResult result;
  double wall_s = 0.0;
  double cpu_s = 0.0;
};

TrialFigures time_trial(const std::string& task, const std::string& interface,
                        const StudyBenchOptions& o, const std::filesystem::path& logs) {
  eval::TrialSpec spec;
  spec.scene = task;
  spec.interface = interface;
  spec.phase = task == "training" ? "training" : task == "cleaning" ? "II" : "I";
  spec.participant = 1;
  spec.seed = o.seed;
  spec.profile = eval::sample_participant_profile(eval::participant_seed(o.seed, 1));
  spec.time_limit_s = task == "cleaning" ? 900.0 : 300.0;
  spec.log_path = logs / (task + "_" + interface + ".bflog");
  std::filesystem::remove(spec.log_path);
  spec.data_dir = app::data_dir();  // $BODYFOLLOW_DATA_DIR, as `bodyfollow study` reads
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_seconds();
  TrialFigures f;
  f.result = eval::run_trial(spec);
  f.cpu_s = process_cpu_seconds() - cpu_start;
  f.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return f;
}

void run_study_bench(const StudyBenchOptions& o) {
  const std::filesystem::path logs = std::filesystem::temp_directory_path() /
                                     ("bodyfollow-bench-study-" + std::to_string(getpid()));
  std::filesystem::create_directories(logs);
  struct Case {
    const char* task;
    const char* interface;
  };
  std::vector<Case> cases{{"training", "coupled"},
                          {"collecting", "coupled"},
                          {"organizing", "coupled"},
                          {"transferring", "coupled"},
                          {"cleaning", "choice"}};
  if (o.baseline) {
    for (const char* task : {"collecting", "organizing", "transferring"}) {
      cases.push_back({task, "baseline"});
    }
  }
  nlohmann::json out;
  if (!o.json) {
    std::printf(
        "One trial per task, participant 1 of seed %llu, headless, one process "
        "(goal >= 20x real time)\n",
        static_cast<unsigned long long>(o.seed));
  }
  for (const Case& c : cases) {
    const TrialFigures f = time_trial(c.task, c.interface, o, logs);
    const double sim = f.result.sim_time_s;
    const nlohmann::json figures{{"interface", c.interface},
                                 {"speedup", f.wall_s > 0 ? sim / f.wall_s : 0.0},
                                 {"cpu_speedup", f.cpu_s > 0 ? sim / f.cpu_s : 0.0},
                                 {"sim_s", sim},
                                 {"wall_s", f.wall_s},
                                 {"completed", f.result.completed},
                                 {"failure", f.result.failure}};
    const std::string key =
        std::string(c.task) + (std::string(c.interface) == "baseline" ? "_baseline" : "");
    out[key] = figures;
    if (!o.json) {
      std::printf(
          "  %-13s %-8s %6.1f s simulated in %6.1f s wall: %5.1fx real time "
          "(%5.1fx per CPU second)  %s\n",
          c.task, c.interface, sim, f.wall_s, figures["speedup"].get<double>(),
          figures["cpu_speedup"].get<double>(),
          f.result.completed ? "completed" : ("failed: " + f.result.failure).c_str());
    }
  }
  std::filesystem::remove_all(logs);
  if (o.json) std::printf("%s\n", out.dump(2).c_str());
}

}  // namespace

void add_study_bench(CLI::App& bench) {
  auto o = std::make_shared<StudyBenchOptions>();
  auto* cmd = bench.add_subcommand(
      "study", "Simulated seconds per wall second of one study trial per task (goal >= 20x)");
  cmd->add_option("--seed", o->seed, "Study seed (participant 1's profile and the trial seed)")
      ->capture_default_str();
  cmd->add_flag("--baseline", o->baseline, "Also time the Phase I tasks in the baseline interface");
  cmd->add_flag("--json", o->json,
                "Print JSON: {\"<task>\": {\"speedup\", \"cpu_speedup\", \"sim_s\", \"wall_s\", "
                "\"completed\", ...}}");
  cmd->callback([o] { run_study_bench(*o); });
}

}  // namespace bodyfollow::bench
