// `bodyfollow explain [--config F] [--markdown]`: the control mapping in force, laid out
// like the paper's Table I, with the thresholds and speeds the controller would use.
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "bodyfollow/config/app_config.hpp"
#include "bodyfollow/config/yaml_reader.hpp"
#include "bodyfollow/core/mapping_table.hpp"
#include "bodyfollow/core/names.hpp"
#include "commands.hpp"

namespace bodyfollow::app {
namespace {

// Reads the controller configuration of a file (strict loader: every problem reported).
core::ControllerConfig load_controller_config(const std::string& path) {
  return config::load<config::AppConfig>(path).controller;
}

std::string in_force(const std::string& mode) {
  if (mode == "baseline") return "mode baseline: the baseline column drives it";
  if (mode == "coupled") return "mode coupled: the coupled column drives it";
  if (mode == "both") return "mode both: coupled, the touchpad overriding while pressed";
  return mode;  // head, arms: direct control in both interfaces
}

void print_text(const core::MappingTable& table, const core::ChannelModes& modes,
                const std::string& source) {
  std::printf("Control mapping in force (paper, Table I) from %s\n", source.c_str());
  std::printf("modes: torso %s, base rotation %s, base forward/backward %s, base sideways %s\n\n",
              std::string(core::to_string(modes.torso)).c_str(),
              std::string(core::to_string(modes.base_rotation)).c_str(),
              std::string(core::to_string(modes.base_forward_backward)).c_str(),
              std::string(core::to_string(modes.base_sideways)).c_str());
  for (const core::MappingRow& row : table.rows) {
    std::printf("%s  [%s]\n", row.component.c_str(), in_force(row.mode).c_str());
    const char* label = "  baseline:  ";
    for (const std::string& line : row.baseline) {
      std::printf("%s%s\n", label, line.c_str());
      label = "             ";
    }
    label = "  coupled:   ";
    for (const std::string& line : row.coupled) {
      std::printf("%s%s\n", label, line.c_str());
      label = "             ";
    }
    std::printf("\n");
  }
  for (const std::string& note : table.notes) std::printf("- %s\n", note.c_str());
}

void print_markdown(const core::MappingTable& table, const std::string& source) {
  std::printf("| Component | Mode | Baseline | Coupled egocentric |\n|---|---|---|---|\n");
  const auto cell = [](const std::vector<std::string>& lines) {
    std::string s;
    for (const std::string& l : lines) s += (s.empty() ? "" : "<br>") + l;
    return s;
  };
  for (const core::MappingRow& row : table.rows) {
    std::printf("| %s | %s | %s | %s |\n", row.component.c_str(), row.mode.c_str(),
                cell(row.baseline).c_str(), cell(row.coupled).c_str());
  }
  std::printf("\nFrom %s.\n\n", source.c_str());
  for (const std::string& note : table.notes) std::printf("- %s\n", note.c_str());
}

}  // namespace

void add_explain_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "explain", "Print the control mapping in force (like Table I) with its thresholds");
  cmd->footer(
      "Rows: head, arms, torso, base rotation, base forward/backward, base sideways; for each\n"
      "the baseline (touchpad) rule and the coupled egocentric rules (eqs. 2-7) with the\n"
      "thresholds and speeds in force, and which one the channel's mode selects.\n"
      "Without --config: the built-in controller defaults.\n"
      "Example: bodyfollow explain --config config/default.yaml");
  auto path = std::make_shared<std::string>();
  auto markdown = std::make_shared<bool>(false);
  cmd->add_option("-c,--config", *path, "Configuration file whose controller section to show");
  cmd->add_flag("--markdown", *markdown, "Print a Markdown table (as in docs/controller.md)");
  cmd->callback([path, markdown] {
    const core::ControllerConfig config =
        path->empty() ? core::ControllerConfig{} : load_controller_config(*path);
    const std::string source = path->empty() ? "the built-in defaults" : *path;
    const core::MappingTable table = core::mapping_table(config);
    if (*markdown) {
      print_markdown(table, source);
    } else {
      print_text(table, config.modes, source);
    }
  });
}

}  // namespace bodyfollow::app
