#pragma once
// MuJoCo's default error handler prints the message and waits for Enter before exiting, which
// would hang a headless run or a test. These handlers replace it: an error throws
// std::runtime_error("MuJoCo error: ...") (MuJoCo's own Python bindings throw from this
// callback too), a warning is printed to stderr with a "MuJoCo warning:" prefix and never
// blocks. Installed once per process at set-up (model loading, MujocoRobot construction);
// nothing in a tick installs or changes them.
namespace bodyfollow::sim {

// Idempotent and thread-safe. Called by load_model_file/load_model_string/make_data.
void install_mujoco_error_handlers();

}  // namespace bodyfollow::sim
