#include "bodyfollow/sim/mujoco_model.hpp"

#include <array>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "bodyfollow/sim/mujoco_errors.hpp"

namespace bodyfollow::sim {
namespace {

constexpr int kErrorSize = 1024;

ModelPtr checked(mjModel* model, const std::array<char, kErrorSize>& error,
                 const std::string& source) {
  if (model == nullptr) {
    throw std::runtime_error("MuJoCo could not load " + source + ": " + error.data());
  }
  if (error[0] != '\0') {
    // mj_loadXML reports compiler warnings in `error` even when it returns a model.
    mj_deleteModel(model);
    throw std::runtime_error("MuJoCo warned while loading " + source + ": " + error.data());
  }
  return ModelPtr(model);
}

}  // namespace

ModelPtr load_model_file(const std::filesystem::path& path) {
  install_mujoco_error_handlers();
  std::array<char, kErrorSize> error{};
  mjModel* model = mj_loadXML(path.string().c_str(), nullptr, error.data(), kErrorSize);
  return checked(model, error, path.string());
}

ModelPtr load_model_string(std::string_view xml, const std::string& virtual_name) {
  install_mujoco_error_handlers();
  // mjVFS holds fixed-size name tables (megabytes): keep it off the stack.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const std::string file_name = std::filesystem::path(virtual_name).filename().string();
  if (mj_makeEmptyFileVFS(vfs.get(), file_name.c_str(), static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error("MuJoCo's virtual file system refused " + virtual_name);
  }
  const int index = mj_findFileVFS(vfs.get(), file_name.c_str());
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  std::array<char, kErrorSize> error{};
  mjModel* model = mj_loadXML(file_name.c_str(), vfs.get(), error.data(), kErrorSize);
  mj_deleteVFS(vfs.get());
  return checked(model, error, virtual_name);
}

DataPtr make_data(const mjModel& model) {
  install_mujoco_error_handlers();
  mjData* data = mj_makeData(&model);
  if (data == nullptr) throw std::runtime_error("MuJoCo could not allocate mjData");
  return DataPtr(data);
}

int require_id(const mjModel& model, mjtObj type, std::string_view name) {
  const std::string key(name);
  const int id = mj_name2id(&model, type, key.c_str());
  if (id < 0) {
    throw std::invalid_argument("MuJoCo model has no " + std::string(mju_type2Str(type)) +
                                " named '" + key + "'");
  }
  return id;
}

}  // namespace bodyfollow::sim
