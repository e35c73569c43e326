#include "bodyfollow/sim/mujoco_errors.hpp"

#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <string>

#include <mujoco/mujoco.h>

namespace bodyfollow::sim {
namespace {

// MuJoCo calls these through its global function pointers: the process-wide handler is
// MuJoCo's design, not ours, so this is the one place the module touches global state.
void throw_mujoco_error(const char* message) {
  throw std::runtime_error(std::string("MuJoCo error: ") + (message != nullptr ? message : "?"));
}

void print_mujoco_warning(const char* message) {
  // fprintf allocates nothing here (stderr is unbuffered): safe even if a step warns.
  std::fprintf(stderr, "MuJoCo warning: %s\n", message != nullptr ? message : "?");
}

}  // namespace

void install_mujoco_error_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = throw_mujoco_error;
    mju_user_warning = print_mujoco_warning;
  });
}

}  // namespace bodyfollow::sim
