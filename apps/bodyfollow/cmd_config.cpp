// `bodyfollow config ...`: check configuration files, show the effective configuration,
// print the reference.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "bodyfollow/config/app_config.hpp"
#include "bodyfollow/config/markdown_reference.hpp"
#include "bodyfollow/config/yaml_reader.hpp"
#include "bodyfollow/config/yaml_writer.hpp"
#include "commands.hpp"
#include "data_paths.hpp"

namespace bodyfollow::app {

namespace {

using config::AppConfig;

// Prints "FILE: ok" or every problem of each file; returns how many files have problems.
int check_files(const std::vector<std::string>& files) {
  int with_problems = 0;
  for (const std::string& file : files) {
    try {
      (void)config::load<AppConfig>(file);
      std::printf("%s: ok\n", file.c_str());
    } catch (const config::ConfigError& e) {
      for (const config::Problem& problem : e.problems()) {
        std::printf("%s\n", config::format_problem(e.source(), problem).c_str());
      }
      ++with_problems;
    }
  }
  return with_problems;
}

void add_check(CLI::App& group) {
  auto* check = group.add_subcommand("check", "Check configuration files; list every problem");
  check->footer(
      "Strict: every key must be present, no other key may be, and each value must have its\n"
      "type and lie within its bounds. Prints \"FILE: ok\", or every problem as\n"
      "FILE:LINE: key.path: message. Exit code 1 when any file has a problem.\n"
      "Example: bodyfollow config check my.yaml");
  auto files = std::make_shared<std::vector<std::string>>();
  check->add_option("FILE", *files, "Configuration file(s) to check")->required();
  check->callback([files] {
    if (check_files(*files) > 0) throw CLI::RuntimeError(1);
  });
}

void add_show(CLI::App& group) {
  auto* show = group.add_subcommand("show", "Print the effective configuration as documented YAML");
  show->footer(
      "Prints a complete configuration file with a comment above each key (doc, type, unit,\n"
      "bounds); the output is itself a valid configuration file. Fails, listing every\n"
      "problem, when the file does not load.\n"
      "Examples:\n"
      "  bodyfollow config show --config my.yaml\n"
      "  bodyfollow config show --defaults > config/default.yaml");
  auto path = std::make_shared<std::string>(default_config().string());
  auto defaults = std::make_shared<bool>(false);
  auto* config_option =
      show->add_option("-c,--config", *path, "Configuration file to read")->capture_default_str();
  show->add_flag("--defaults", *defaults,
                 "Print the built-in defaults without reading a file\n"
                 "(config/default.yaml is this output)")
      ->excludes(config_option);
  show->callback([path, defaults] {
    const AppConfig effective = *defaults ? AppConfig{} : config::load<AppConfig>(*path);
    std::fputs(config::to_yaml(effective).c_str(), stdout);
  });
}

void add_doc(CLI::App& group) {
  auto* doc = group.add_subcommand("doc", "Print the configuration reference in Markdown");
  doc->footer(
      "One table per section with each key's path, type, unit, default, bounds and\n"
      "description. docs/configuration.md is this output (a test keeps it so):\n"
      "  bodyfollow config doc > docs/configuration.md");
  doc->callback([] { std::fputs(config::markdown_reference(AppConfig{}).c_str(), stdout); });
}

}  // namespace

void add_config_commands(CLI::App& app) {
  auto* group = app.add_subcommand(
      "config", "Configuration files: check, show the effective one, print the reference");
  group->require_subcommand(1);
  add_check(*group);
  add_show(*group);
  add_doc(*group);
  group->footer(  // after the subcommands, which would otherwise inherit it
      "The default configuration is config/default.yaml in the data folder\n"
      "($BODYFOLLOW_DATA_DIR if set, else the source tree). Reference: docs/configuration.md.\n"
      "Run `bodyfollow config <command> --help` for each command.");
}

}  // namespace bodyfollow::app
