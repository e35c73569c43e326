// Completion of simulated-participant trials over seeds (issue 9, "Must show"): runs
// eval::run_trial for each task x interface x seed given on the command line, each with its
// own sampled participant profile, and prints one line per trial (outcome, failure, task
// time, simulated seconds per wall second) and a completion table.
//   trial_completion <seeds> <task:interface>...   e.g. trial_completion 5 collecting:coupled
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

#include "bodyfollow/eval/participant_profile.hpp"
#include "bodyfollow/eval/study_protocol.hpp"
#include "bodyfollow/eval/trial_runner.hpp"
#include "data_paths.hpp"

int main(int argc, char** argv) {
  using namespace bodyfollow;
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s <seeds> <task:interface>...\n", argv[0]);
    return 2;
  }
  const int seeds = std::atoi(argv[1]);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "trial_completion";
  std::filesystem::create_directories(dir);
  std::map<std::string, std::pair<int, int>> table;
  for (int a = 2; a < argc; ++a) {
    const std::string arg = argv[a];
    const std::string task = arg.substr(0, arg.find(':'));
    const std::string interface = arg.substr(arg.find(':') + 1);
    for (int seed = 1; seed <= seeds; ++seed) {
      eval::TrialSpec spec;
      spec.scene = task;
      spec.interface = interface;
      spec.phase = interface == "choice" ? "II" : "I";
      spec.participant = seed;
      spec.seed = static_cast<std::uint64_t>(seed);
      spec.profile = eval::sample_participant_profile(spec.seed);
      // The study's time limits (Phase II runs longer).
      if (spec.phase == "II")
        spec.time_limit_s = eval::StudyProtocolOptions{}.phase_two_time_limit_s;
      spec.data_dir = app::data_dir();
      spec.log_path = dir / (task + "_" + interface + "_" + std::to_string(seed) + ".bflog");
      std::filesystem::remove(spec.log_path);
      const eval::TrialResult r = eval::run_trial(spec);
      std::printf("%-12s %-8s seed %d: %s%s%s task %.1f s, sim/wall %.1fx, presses %d\n",
                  task.c_str(), interface.c_str(), seed, r.completed ? "completed" : "FAILED",
                  r.failure.empty() ? "" : " ", r.failure.c_str(), r.task_time_s,
                  r.sim_time_s / r.wall_time_s, r.measures.presses.total);
      std::fflush(stdout);
      auto& [done, total] = table[arg];
      done += r.completed ? 1 : 0;
      ++total;
    }
  }
  std::printf("\n| task:interface | completed |\n|---|---|\n");
  for (const auto& [key, counts] : table) {
    std::printf("| %s | %d / %d |\n", key.c_str(), counts.first, counts.second);
  }
  return 0;
}
