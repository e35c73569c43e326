#include "commands.hpp"

namespace bodyfollow::app {
void add_robot_commands(CLI::App& app) { app.add_subcommand("robot", "Robot model: info, fk"); }
}  // namespace bodyfollow::app
