// The contact prefilter (contact_prefilter.hpp) must leave the simulation bit for bit as it is
// without it, while skipping pairs that MuJoCo would send to its convex collider.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "bodyfollow/sim/contact_prefilter.hpp"
#include "bodyfollow/sim/mujoco_model.hpp"
#include "bodyfollow/sim/mujoco_robot.hpp"
#include "bodyfollow/sim/scene_description.hpp"
#include "sim_test_support.hpp"

namespace bodyfollow::sim {
namespace {

// Counts the pairs the prefilter skips beyond MuJoCo's own rules (test only: one thread).
long g_skipped = 0;
int counting_prefilter(const mjModel* m, mjData* d, int g1, int g2) {
  const int skip = contact_prefilter(m, d, g1, g2);
  if (skip && !builtin_contact_filter(m, g1, g2)) ++g_skipped;
  return skip;
}

struct SwingRun {
  std::vector<double> qpos;   // every tick's positions, concatenated
  std::vector<int> contacts;  // every tick's contact count
  long cylinder_contacts = 0;
};

// The robot drives into the cleaning scene's high table with its arms swinging to seeded
// random targets: its links (cylinders) touch the table, the bottle on it and each other.
SwingRun drive_and_swing(mjfConFilt filter) {
  SimConfig config;
  config.lasers.enabled = false;
  MujocoRobot robot(scene_mjcf_path(testing::source_dir(), "cleaning"), config);
  mjcb_contactfilter = filter;  // after the constructor, which installs the prefilter
  const mjModel& m = robot.model();
  std::mt19937_64 rng(3);
  core::JointTargets targets;
  core::JointStates s;
  robot.read_joint_states(s);
  targets.position = s.position;
  SwingRun run;
  for (int tick = 0; tick < 700; ++tick) {
    if (tick % 50 == 0) {
      for (std::size_t i = 0; i < core::kPortJointCount; ++i) {
        const int j = mj_name2id(&m, mjOBJ_JOINT, std::string(core::kPortJointNames[i]).c_str());
        std::uniform_real_distribution<double> u(m.jnt_range[2 * j], m.jnt_range[2 * j + 1]);
        targets.position[i] = u(rng);
      }
      robot.send_joint_targets(targets);
    }
    robot.send_base_twist({0.15, 0.0, 0.0});
    robot.advance(0.01);
    const mjData& d = robot.data();
    run.qpos.insert(run.qpos.end(), d.qpos, d.qpos + m.nq);
    run.contacts.push_back(d.ncon);
    for (int c = 0; c < d.ncon; ++c) {
      if (m.geom_type[d.contact[c].geom1] == mjGEOM_CYLINDER ||
          m.geom_type[d.contact[c].geom2] == mjGEOM_CYLINDER) {
        ++run.cylinder_contacts;
      }
    }
  }
  mjcb_contactfilter = nullptr;
  return run;
}

TEST(ContactPrefilter, TheSimulationIsBitForBitTheSameWithoutIt) {
  const SwingRun without = drive_and_swing(nullptr);
  g_skipped = 0;
  const SwingRun with = drive_and_swing(counting_prefilter);
  mjcb_contactfilter = contact_prefilter;  // restore: the process keeps its prefilter
  // The run does exercise it: links touched things, and pairs MuJoCo would have sent to the
  // convex collider were skipped.
  EXPECT_GT(without.cylinder_contacts, 100);
  EXPECT_GT(g_skipped, 10000);
  EXPECT_EQ(with.contacts, without.contacts);
  ASSERT_EQ(with.qpos.size(), without.qpos.size());
  EXPECT_TRUE(with.qpos == without.qpos);  // bitwise
}

TEST(ContactPrefilter, KeepsMujocosOwnRules) {
  // Two geoms on one welded body, and a pair whose contype/conaffinity do not match, are
  // skipped by MuJoCo's rules whatever their boxes.
  const char* xml = R"(<mujoco><worldbody>
    <body name="a"><joint type="free"/>
      <geom name="a1" type="cylinder" size="0.1 0.1"/><geom name="a2" type="box" size="0.1 0.1 0.1"/>
    </body>
    <body name="b" pos="0.05 0 0"><joint type="free"/>
      <geom name="b1" type="cylinder" size="0.1 0.1" contype="2" conaffinity="2"/>
      <geom name="b2" type="box" size="0.1 0.1 0.1"/>
    </body></worldbody></mujoco>)";
  const ModelPtr model = load_model_string(xml, "prefilter_test.xml");
  const DataPtr data = make_data(*model);
  const mjModel* m = model.get();
  mjData* d = data.get();
  mj_forward(m, d);
  const int a1 = mj_name2id(m, mjOBJ_GEOM, "a1"), a2 = mj_name2id(m, mjOBJ_GEOM, "a2");
  const int b1 = mj_name2id(m, mjOBJ_GEOM, "b1"), b2 = mj_name2id(m, mjOBJ_GEOM, "b2");
  EXPECT_EQ(contact_prefilter(m, d, a1, a2), 1);  // same body
  EXPECT_EQ(contact_prefilter(m, d, a1, b1), 1);  // contype 1 vs conaffinity 2 and back
  EXPECT_EQ(contact_prefilter(m, d, a1, b2), 0);  // overlapping cylinder and box: collide
  // b moved to y = 0.26: the boxes (each 0.2 m across) are apart, so the cylinder-box pair is
  // skipped, where the bounding spheres (radii 0.14 and 0.17, centres 0.265 m apart) would
  // have let it through.
  d->qpos[7 + 1] = 0.26;
  mj_forward(m, d);
  EXPECT_EQ(contact_prefilter(m, d, a1, b2), 1);
  EXPECT_EQ(d->ncon, 0);
}

// A published table answers as the filter does from the model, for every pair and pose of the
// swinging run above, and only for its own model.
TEST(ContactPairTable, AnswersAsTheModelDoesAndOnlyForItsModel) {
  SimConfig config;
  config.lasers.enabled = false;
  MujocoRobot robot(scene_mjcf_path(testing::source_dir(), "cleaning"), config);
  const mjModel* m = &robot.model();
  mjData* d = &robot.mutable_data();
  const ContactPairTable table(*m);
  long box_tests = 0;
  for (int g1 = 0; g1 < m->ngeom; ++g1) {
    for (int g2 = 0; g2 < m->ngeom; ++g2) {
      const int from_model = contact_prefilter(m, d, g1, g2);
      const ScopedContactPairTable published(table);
      EXPECT_EQ(contact_prefilter(m, d, g1, g2), from_model) << g1 << ", " << g2;
      box_tests += table.rule(g1, g2) == ContactPairRule::box_test;
    }
  }
  EXPECT_GT(box_tests, 100);  // arm cylinders against boxes, bottles, each other

  // Another model with the same geom count: its own rules apply, not the published table's.
  const char* xml = R"(<mujoco><worldbody>
    <body name="a"><joint type="free"/><geom type="box" size="0.1 0.1 0.1"/></body>
    <body name="b"><joint type="free"/><geom type="box" size="0.1 0.1 0.1"/></body>
    </worldbody></mujoco>)";
  const ModelPtr collides = load_model_string(xml, "pair_table_a.xml");
  std::string apart_xml = xml;
  apart_xml.replace(apart_xml.rfind("<geom "), 6, "<geom contype=\"2\" conaffinity=\"2\" ");
  const ModelPtr apart = load_model_string(apart_xml, "pair_table_b.xml");
  const DataPtr data = make_data(*apart);
  mj_forward(apart.get(), data.get());
  const ContactPairTable collides_table(*collides);
  EXPECT_EQ(collides_table.rule(0, 1), ContactPairRule::collide);
  const ScopedContactPairTable published(collides_table);
  EXPECT_FALSE(collides_table.describes(apart.get()));
  EXPECT_EQ(contact_prefilter(apart.get(), data.get(), 0, 1), 1);  // contype 2 vs 1: skipped
}

}  // namespace
}  // namespace bodyfollow::sim
