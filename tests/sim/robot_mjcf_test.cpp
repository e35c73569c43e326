// The generated MJCF is the URDF: same joints, limits, masses, and body poses equal to the
// kinematics module's FK on random configurations.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "bodyfollow/kinematics/robot_model.hpp"
#include "bodyfollow/sim/mujoco_model.hpp"
#include "bodyfollow/sim/robot_mjcf.hpp"
#include "sim_test_support.hpp"

namespace bodyfollow::sim {
namespace {

using kinematics::JointType;
using kinematics::RobotModel;

const RobotModel& urdf_model() {
  static const RobotModel model =
      RobotModel::from_urdf_file(robot_urdf_path(testing::source_dir()));
  return model;
}

const mjModel& shipped_mjcf() {
  static const ModelPtr model = load_model_file(robot_mjcf_path(testing::source_dir()));
  return *model;
}

TEST(RobotMjcf, ShippedFileIsWhatTheGeneratorWritesFromTheUrdf) {
  std::ifstream in(robot_mjcf_path(testing::source_dir()));
  std::ostringstream shipped;
  shipped << in.rdbuf();
  EXPECT_EQ(shipped.str(), generate_robot_mjcf(robot_urdf_path(testing::source_dir())))
      << "regenerate with: bodyfollow sim --write-robot-mjcf "
      << robot_mjcf_path(testing::source_dir());
}

TEST(RobotMjcf, HasEveryUrdfJointWithItsLimitsAndEveryLinkWithItsMass) {
  const mjModel& m = shipped_mjcf();
  const RobotModel& urdf = urdf_model();
  for (const int index : urdf.movable_joints()) {
    const auto& joint = urdf.joints()[static_cast<std::size_t>(index)];
    const int j = mj_name2id(&m, mjOBJ_JOINT, joint.name.c_str());
    ASSERT_GE(j, 0) << joint.name;
    if (joint.type == JointType::continuous) {
      EXPECT_EQ(m.jnt_limited[j], 0) << joint.name;
      continue;
    }
    EXPECT_EQ(m.jnt_limited[j], 1) << joint.name;
    EXPECT_DOUBLE_EQ(m.jnt_range[2 * j], joint.limits.lower) << joint.name;
    EXPECT_DOUBLE_EQ(m.jnt_range[2 * j + 1], joint.limits.upper) << joint.name;
  }
  double total = 0.0;
  for (const auto& link : urdf.links()) {
    const int b = mj_name2id(&m, mjOBJ_BODY, link.name.c_str());
    ASSERT_GE(b, 0) << link.name;
    EXPECT_NEAR(m.body_mass[b], link.mass, 1e-12) << link.name;
    total += link.mass;
  }
  EXPECT_NEAR(mj_getTotalmass(&m), total, 1e-9);
}

TEST(RobotMjcf, BodyPosesEqualKinematicsFkOnRandomConfigurations) {
  const mjModel& m = shipped_mjcf();
  const RobotModel& urdf = urdf_model();
  DataPtr d = make_data(m);
  std::vector<kinematics::Chain> chains;
  for (const auto& link : urdf.links()) chains.push_back(urdf.chain(urdf.root_link(), link.name));

  std::mt19937_64 rng(20261213);
  double worst_position = 0.0;
  double worst_rotation = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    mj_resetData(&m, d.get());
    std::vector<double> q_by_joint(urdf.joints().size(), 0.0);
    for (const int index : urdf.movable_joints()) {
      const auto& joint = urdf.joints()[static_cast<std::size_t>(index)];
      const bool bounded = joint.type != JointType::continuous;
      const double lo = bounded ? joint.limits.lower : -3.14159;
      const double hi = bounded ? joint.limits.upper : 3.14159;
      const double q = std::uniform_real_distribution<double>(lo, hi)(rng);
      q_by_joint[static_cast<std::size_t>(index)] = q;
      d->qpos[m.jnt_qposadr[mj_name2id(&m, mjOBJ_JOINT, joint.name.c_str())]] = q;
    }
    mj_kinematics(&m, d.get());
    for (std::size_t l = 0; l < chains.size(); ++l) {
      const kinematics::Chain& chain = chains[l];
      kinematics::JointVector q(chain.dof());
      for (int i = 0; i < chain.dof(); ++i) {
        q[i] = q_by_joint[static_cast<std::size_t>(
            chain.model_joint_indices()[static_cast<std::size_t>(i)])];
      }
      kinematics::Pose X_BL;
      chain.forward(q, X_BL);
      const int b = mj_name2id(&m, mjOBJ_BODY, urdf.links()[l].name.c_str());
      const Eigen::Map<const Eigen::Vector3d> p_mj(d->xpos + 3 * b);
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_mj(d->xmat + 9 * b);
      worst_position = std::max(worst_position, (p_mj - X_BL.translation()).norm());
      worst_rotation = std::max(worst_rotation, (R_mj - X_BL.linear()).cwiseAbs().maxCoeff());
    }
  }
  RecordProperty("worst_position_error_m", std::to_string(worst_position));
  std::printf("worst body position error %.3g m, rotation entry %.3g\n", worst_position,
              worst_rotation);
  EXPECT_LT(worst_position, 1e-6);
  EXPECT_LT(worst_rotation, 1e-6);
}

}  // namespace
}  // namespace bodyfollow::sim
