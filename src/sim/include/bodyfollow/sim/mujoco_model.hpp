#pragma once
// Owning handles for MuJoCo's model and data, and strict loading: set-up code throws with the
// file and MuJoCo's message, and any compiler warning is an error (as MuJoCo's own tests do).
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include <mujoco/mujoco.h>

namespace bodyfollow::sim {

struct ModelDeleter {
  void operator()(mjModel* m) const noexcept { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const noexcept { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Loads an MJCF (or URDF) file. Throws std::runtime_error with the path and MuJoCo's error.
[[nodiscard]] ModelPtr load_model_file(const std::filesystem::path& path);

// Loads a model from text held in memory, as if it were the file `virtual_name` (used for
// relative includes: pass a name inside the folder the includes are relative to).
[[nodiscard]] ModelPtr load_model_string(std::string_view xml, const std::string& virtual_name);

[[nodiscard]] DataPtr make_data(const mjModel& model);

// Index of a named element; throws std::invalid_argument naming the kind and the name.
[[nodiscard]] int require_id(const mjModel& model, mjtObj type, std::string_view name);

}  // namespace bodyfollow::sim
