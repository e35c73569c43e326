// The study scenes: each YAML description loads strictly, its shipped MJCF is what the
// generator writes from it, MuJoCo loads it without warnings, and the objects rest on their
// furniture (they do not fall through or start in collision).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "bodyfollow/sim/mujoco_robot.hpp"
#include "bodyfollow/sim/scene_description.hpp"
#include "bodyfollow/sim/scene_mjcf.hpp"
#include "sim_test_support.hpp"

namespace bodyfollow::sim {
namespace {

class Scene : public ::testing::TestWithParam<const char*> {};

TEST_P(Scene, ShippedMjcfIsGeneratedFromItsDescription) {
  const auto root = testing::source_dir();
  const SceneDescription scene = load_scene_description(scene_yaml_path(root, GetParam()));
  EXPECT_EQ(scene.name, GetParam());
  std::ifstream in(scene_mjcf_path(root, GetParam()));
  std::ostringstream shipped;
  shipped << in.rdbuf();
  EXPECT_EQ(shipped.str(), generate_scene_mjcf(scene))
      << "regenerate with: bodyfollow sim --write-scenes";
}

TEST_P(Scene, ObjectsRestOnTheirFurnitureAfterSettling) {
  const auto root = testing::source_dir();
  const SceneDescription scene = load_scene_description(scene_yaml_path(root, GetParam()));
  SimConfig config;
  config.lasers.enabled = false;
  config.initial_base = scene.robot_start;
  MujocoRobot robot(scene_mjcf_path(root, GetParam()), config);
  robot.advance(1.0);
  for (const SceneObject& object : scene.objects) {
    if (object.kind == ObjectKind::cloth) continue;  // a composite, checked by its skin in docs
    const int body = mj_name2id(&robot.model(), mjOBJ_BODY, object.name.c_str());
    ASSERT_GE(body, 0) << object.name;
    const double* p = robot.data().xpos + 3 * body;
    EXPECT_NEAR(p[0], object.position[0], 0.01) << object.name;
    EXPECT_NEAR(p[1], object.position[1], 0.01) << object.name;
    EXPECT_NEAR(p[2], object.position[2], 0.01) << object.name << " sank or fell";
  }
}

INSTANTIATE_TEST_SUITE_P(StudyScenes, Scene, ::testing::ValuesIn(kSceneNames));

TEST(SceneDescription, ReadsAFastRegionAndRejectsUnknownKeysAndUnknownTargets) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto write = [&](const std::string& text) {
    const auto path = dir / "bodyfollow_scene_test.yaml";
    std::ofstream(path) << text;
    return path;
  };
  const std::string head =
      "name: t\nsummary: s\nrobot_start: [0, 0, 0]\n"
      "furniture:\n  - {name: table, kind: box, center: [1, 0], size: [1, 1], bottom: 0, top: "
      "0.7}\n";
  EXPECT_NO_THROW((void)load_scene_description(write(
      head +
      "objects:\n  - {name: b, kind: bottle, position: [1, 0, 0.7], target: "
      "table_top}\ntargets:\n  - {name: table_top, center: [1, 0, 0.8], size: [1, 1, 0.2]}\n")));
  try {
    (void)load_scene_description(write(head + "colour: red\nobjects: []\n"));
    FAIL() << "an unknown key was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("scene.colour: unknown key"), std::string::npos)
        << e.what();
  }
  const SceneDescription fast = load_scene_description(
      write(head + "fast_region: {center: [-0.2, 0.1], size: [0.4, 0.6]}\nobjects: []\n"));
  ASSERT_TRUE(fast.fast_region.has_value());
  EXPECT_EQ(fast.fast_region->center, (Vec2{-0.2, 0.1}));
  EXPECT_EQ(fast.fast_region->size, (Vec2{0.4, 0.6}));
  EXPECT_FALSE(load_scene_description(write(head + "objects: []\n")).fast_region.has_value());
  try {
    (void)load_scene_description(
        write(head + "fast_region: {center: [0, 0], size: [0.5, 0]}\nobjects: []\n"));
    FAIL() << "an empty fast region was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("fast_region.size"), std::string::npos) << e.what();
  }
  try {
    (void)load_scene_description(write(
        head + "objects:\n  - {name: b, kind: bottle, position: [1, 0, 0.7], target: shelf}\n"));
    FAIL() << "an unknown target was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("objects[0].target"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace bodyfollow::sim
