#pragma once
// A study scene as the safety layer and the GUI read it (models/scenes/<name>.yaml): the
// furniture as axis-aligned boxes with their top heights, the named target regions, and the
// objects with their start poses and targets. The scene's MJCF is generated from it
// (scene_mjcf.hpp), so the physics and the description cannot disagree. World frame = odom;
// the robot starts at robot_start.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace bodyfollow::sim {

using Vec2 = std::array<double, 2>;
using Vec3 = std::array<double, 3>;

enum class FurnitureKind { box, container };

// A solid box from `bottom` to `top` over the footprint `center` ± `size`/2 (m). A container
// (bin, basket, wall organizer) is an open-topped box with walls of `wall` thickness; its
// interior is also a target region named after it.
struct FurnitureBox {
  std::string name;
  FurnitureKind kind = FurnitureKind::box;
  Vec2 center{};
  Vec2 size{};
  double bottom = 0.0;
  double top = 0.0;
  double wall = 0.02;
  std::array<double, 4> rgba{0.55, 0.4, 0.25, 1.0};
};

// An axis-aligned region (m): an object rests "inside" when its centre is in it.
struct TargetRegion {
  std::string name;
  Vec3 center{};
  Vec3 size{};
};

enum class ObjectKind { bottle, spray_bottle, cloth };

struct SceneObject {
  std::string name;
  ObjectKind kind = ObjectKind::bottle;
  Vec3 position{};     // bottom centre at the start (m)
  std::string target;  // a TargetRegion name
};

// An axis-aligned floor area (m): `center` ± `size`/2.
struct FloorRegion {
  Vec2 center{};
  Vec2 size{};
};

struct SceneDescription {
  std::string name;
  std::string summary;
  std::array<double, 3> robot_start{};  // x, y, yaw of base_footprint in odom
  std::vector<FurnitureBox> furniture;
  std::vector<TargetRegion> targets;  // includes each container's interior
  std::vector<SceneObject> objects;
  // The open middle of the workspace where the base runs in fast mode (system-spec Sec. III,
  // the GUI's purple region), for the base centre; none: the safety config decides.
  std::optional<FloorRegion> fast_region;
};

// The scenes of the study (system-spec Sec. IV), in the order the docs list them.
inline constexpr std::array<const char*, 5> kSceneNames{"training", "collecting", "organizing",
                                                        "transferring", "cleaning"};

// Strict YAML: an unknown or missing key, or a target that names no region, throws
// std::runtime_error with the file and the key path.
[[nodiscard]] SceneDescription load_scene_description(const std::filesystem::path& yaml);

[[nodiscard]] std::filesystem::path scene_yaml_path(const std::filesystem::path& source_dir,
                                                    const std::string& scene);
[[nodiscard]] std::filesystem::path scene_mjcf_path(const std::filesystem::path& source_dir,
                                                    const std::string& scene);

// Object dimensions (m, kg) used by the generator and by task checks.
struct ObjectShape {
  double radius;
  double height;
  double mass;
};
[[nodiscard]] ObjectShape object_shape(ObjectKind kind);

// The container (bin, basket, wall organizer) called `name`, or nullptr: a target region of
// that name is its interior.
[[nodiscard]] const FurnitureBox* container_named(const SceneDescription& scene,
                                                  std::string_view name);

}  // namespace bodyfollow::sim
