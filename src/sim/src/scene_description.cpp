#include "bodyfollow/sim/scene_description.hpp"

#include <yaml-cpp/yaml.h>

#include <set>
#include <stdexcept>

namespace bodyfollow::sim {
namespace {

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw std::runtime_error(file_ + ": " + path + ": " + what);
  }

  // Every key of `node` must be in `allowed`.
  void only_keys(const YAML::Node& node, const std::string& path,
                 std::initializer_list<const char*> allowed) const {
    if (!node.IsMap()) fail(path, "expected a mapping");
    for (const auto& item : node) {
      const auto key = item.first.as<std::string>();
      bool known = false;
      for (const char* a : allowed) known = known || key == a;
      if (!known) fail(path + "." + key, "unknown key");
    }
  }

  YAML::Node need(const YAML::Node& node, const std::string& path, const char* key) const {
    const YAML::Node child = node[key];
    if (!child) fail(path + "." + key, "missing");
    return child;
  }

  template <class T>
  T get(const YAML::Node& node, const std::string& path, const char* key) const {
    try {
      return need(node, path, key).as<T>();
    } catch (const YAML::Exception& e) {
      fail(path + "." + key, std::string("wrong type: ") + e.what());
    }
  }

  template <std::size_t N>
  std::array<double, N> numbers(const YAML::Node& node, const std::string& path,
                                const char* key) const {
    const YAML::Node seq = need(node, path, key);
    if (!seq.IsSequence() || seq.size() != N) {
      fail(path + "." + key, "expected " + std::to_string(N) + " numbers");
    }
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = seq[i].as<double>();
    return out;
  }

 private:
  std::string file_;
};

}  // namespace

ObjectShape object_shape(ObjectKind kind) {
  switch (kind) {
    case ObjectKind::bottle:
      return {0.032, 0.20, 0.25};
    case ObjectKind::spray_bottle:
      return {0.036, 0.24, 0.30};
    case ObjectKind::cloth:
      // Half-width of the square; thickness = its particles' diameter (scene_mjcf.cpp).
      return {0.12, 0.02, 0.05};
  }
  return {0.0, 0.0, 0.0};
}

const FurnitureBox* container_named(const SceneDescription& scene, std::string_view name) {
  for (const FurnitureBox& box : scene.furniture) {
    if (box.kind == FurnitureKind::container && box.name == name) return &box;
  }
  return nullptr;
}

SceneDescription load_scene_description(const std::filesystem::path& yaml) {
  const Reader r(yaml.string());
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml.string());
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(yaml.string() + ": " + e.what());
  }
  r.only_keys(root, "scene",
              {"name", "summary", "robot_start", "furniture", "targets", "objects", "fast_region"});
  SceneDescription scene;
  scene.name = r.get<std::string>(root, "scene", "name");
  scene.summary = r.get<std::string>(root, "scene", "summary");
  scene.robot_start = r.numbers<3>(root, "scene", "robot_start");

  std::set<std::string> names;
  auto unique = [&](const std::string& path, const std::string& name) {
    if (!names.insert(name).second) r.fail(path, "name '" + name + "' is used twice");
  };
  const YAML::Node furniture = r.need(root, "scene", "furniture");
  for (std::size_t i = 0; i < furniture.size(); ++i) {
    const std::string path = "furniture[" + std::to_string(i) + "]";
    const YAML::Node f = furniture[i];
    r.only_keys(f, path, {"name", "kind", "center", "size", "bottom", "top", "wall", "rgba"});
    FurnitureBox box;
    box.name = r.get<std::string>(f, path, "name");
    unique(path, box.name);
    const auto kind = r.get<std::string>(f, path, "kind");
    if (kind == "box") {
      box.kind = FurnitureKind::box;
    } else if (kind == "container") {
      box.kind = FurnitureKind::container;
    } else {
      r.fail(path + ".kind", "expected box or container, got '" + kind + "'");
    }
    box.center = r.numbers<2>(f, path, "center");
    box.size = r.numbers<2>(f, path, "size");
    box.bottom = r.get<double>(f, path, "bottom");
    box.top = r.get<double>(f, path, "top");
    if (f["wall"]) box.wall = f["wall"].as<double>();
    if (f["rgba"]) box.rgba = r.numbers<4>(f, path, "rgba");
    if (!(box.top > box.bottom) || !(box.size[0] > 0.0) || !(box.size[1] > 0.0)) {
      r.fail(path, "expected top > bottom and positive sizes");
    }
    scene.furniture.push_back(box);
    if (box.kind == FurnitureKind::container) {
      const double inner_height = box.top - box.bottom - box.wall;
      scene.targets.push_back(
          {box.name,
           {box.center[0], box.center[1], box.bottom + box.wall + inner_height / 2},
           {box.size[0] - 2 * box.wall, box.size[1] - 2 * box.wall, inner_height}});
    }
  }
  if (const YAML::Node targets = root["targets"]) {
    for (std::size_t i = 0; i < targets.size(); ++i) {
      const std::string path = "targets[" + std::to_string(i) + "]";
      r.only_keys(targets[i], path, {"name", "center", "size"});
      TargetRegion t{r.get<std::string>(targets[i], path, "name"),
                     r.numbers<3>(targets[i], path, "center"),
                     r.numbers<3>(targets[i], path, "size")};
      unique(path, t.name);
      scene.targets.push_back(t);
    }
  }
  if (const YAML::Node fast = root["fast_region"]) {
    r.only_keys(fast, "fast_region", {"center", "size"});
    FloorRegion region{r.numbers<2>(fast, "fast_region", "center"),
                       r.numbers<2>(fast, "fast_region", "size")};
    if (!(region.size[0] > 0.0) || !(region.size[1] > 0.0)) {
      r.fail("fast_region.size", "expected positive sizes");
    }
    scene.fast_region = region;
  }
  const YAML::Node objects = r.need(root, "scene", "objects");
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const std::string path = "objects[" + std::to_string(i) + "]";
    const YAML::Node o = objects[i];
    r.only_keys(o, path, {"name", "kind", "position", "target"});
    SceneObject object;
    object.name = r.get<std::string>(o, path, "name");
    unique(path, object.name);
    const auto kind = r.get<std::string>(o, path, "kind");
    if (kind == "bottle") {
      object.kind = ObjectKind::bottle;
    } else if (kind == "spray_bottle") {
      object.kind = ObjectKind::spray_bottle;
    } else if (kind == "cloth") {
      object.kind = ObjectKind::cloth;
    } else {
      r.fail(path + ".kind", "expected bottle, spray_bottle or cloth, got '" + kind + "'");
    }
    object.position = r.numbers<3>(o, path, "position");
    object.target = r.get<std::string>(o, path, "target");
    bool found = false;
    for (const TargetRegion& t : scene.targets) found = found || t.name == object.target;
    if (!found) r.fail(path + ".target", "no target region named '" + object.target + "'");
    scene.objects.push_back(object);
  }
  return scene;
}

std::filesystem::path scene_yaml_path(const std::filesystem::path& source_dir,
                                      const std::string& scene) {
  return source_dir / "models" / "scenes" / (scene + ".yaml");
}

std::filesystem::path scene_mjcf_path(const std::filesystem::path& source_dir,
                                      const std::string& scene) {
  return source_dir / "models" / "scenes" / (scene + ".xml");
}

}  // namespace bodyfollow::sim
