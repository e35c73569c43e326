// bodyfollow: whole-body VR teleoperation for TIAGo++ OMNI (coupled egocentric control).
#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include "bodyfollow/bench/bench.hpp"
#include "bodyfollow/eval/session_meta.hpp"
#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "bodyfollow — whole-body VR teleoperation of a TIAGo++ OMNI with coupled egocentric\n"
      "control: the operator steers gaze and hands; torso and base follow.\n"
      "Run `bodyfollow <command> --help` for each command."};
  // The version session logs and study records carry: the release and the commit built.
  app.set_version_flag("--version", std::string(bodyfollow::eval::software_version()));
  app.require_subcommand(1);

  bodyfollow::app::add_demo_command(app);
  bodyfollow::app::add_robot_commands(app);
  bodyfollow::app::add_config_commands(app);
  bodyfollow::app::add_sim_command(app);
  bodyfollow::app::add_display_commands(app);
  bodyfollow::app::add_explain_command(app);
  bodyfollow::app::add_study_command(app);
  bodyfollow::app::add_analyze_command(app);
  bodyfollow::app::add_log_commands(app);
  auto* bench = app.add_subcommand("bench", "Benchmarks against the named comparison (--json)");
  bodyfollow::bench::add_bench_commands(*bench);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bodyfollow: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
