#pragma once
// Subcommand groups of the `bodyfollow` program; each is defined in its own cmd_<group>.cpp.
#include <CLI/CLI.hpp>

namespace bodyfollow::app {

void add_robot_commands(CLI::App& app);  // robot info, robot fk

}  // namespace bodyfollow::app
