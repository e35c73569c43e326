// Forward kinematics reproduces the derived positions of ../shared/robot/tiago_facts.md.
#include <gtest/gtest.h>

#include "bodyfollow/kinematics/named_chains.hpp"
#include "test_model.hpp"

namespace bodyfollow::kinematics {
namespace {

using testing::tiago_model;
constexpr double kFactsTolerance = 0.002;  // 2 mm, as the facts sheet rounds to the millimetre

// Pose of `link` in base_footprint with the given named joint values (others zero).
Eigen::Vector3d position_in_base(std::string_view link,
                                 std::initializer_list<std::pair<std::string_view, double>> q) {
  const Chain chain = tiago_model().chain("base_footprint", link);
  JointVector values = JointVector::Zero(chain.dof());
  for (const auto& [name, value] : q) {
    for (int i = 0; i < chain.dof(); ++i) {
      if (chain.joint_names()[static_cast<std::size_t>(i)] == name) values[i] = value;
    }
  }
  Pose X;
  chain.forward(values, X);
  return X.translation();
}

// The final TIAGo++ home pose (facts §6), the same values on both arms, torso 0.15.
std::initializer_list<std::pair<std::string_view, double>> home_pose(std::string_view side) {
  static const std::initializer_list<std::pair<std::string_view, double>> left{
      {"torso_lift_joint", 0.15},   {"arm_left_1_joint", -1.1},   {"arm_left_2_joint", 1.4679},
      {"arm_left_3_joint", 2.714},  {"arm_left_4_joint", 1.7095}, {"arm_left_5_joint", -1.5708},
      {"arm_left_6_joint", 1.3898}, {"arm_left_7_joint", 0.0}};
  static const std::initializer_list<std::pair<std::string_view, double>> right{
      {"torso_lift_joint", 0.15},    {"arm_right_1_joint", -1.1},   {"arm_right_2_joint", 1.4679},
      {"arm_right_3_joint", 2.714},  {"arm_right_4_joint", 1.7095}, {"arm_right_5_joint", -1.5708},
      {"arm_right_6_joint", 1.3898}, {"arm_right_7_joint", 0.0}};
  return side == "left" ? left : right;
}

void expect_near(const Eigen::Vector3d& got, const Eigen::Vector3d& expected, double tol) {
  EXPECT_LT((got - expected).norm(), tol)
      << "got " << got.transpose() << ", expected " << expected.transpose();
}

TEST(FkFacts, HeadCameraLinkAtZeroConfiguration) {
  expect_near(position_in_base("head_front_camera_link", {}), {0.2158, 0.0, 1.0442},
              kFactsTolerance);
}

TEST(FkFacts, TorsoLiftLinkFollowsTheTorsoJoint) {
  expect_near(position_in_base("torso_lift_link", {}), {-0.062, 0.0, 0.8662}, 1e-9);
  expect_near(position_in_base("torso_lift_link", {{"torso_lift_joint", 0.35}}),
              {-0.062, 0.0, 0.8662 + 0.35}, 1e-9);
}

TEST(FkFacts, HeadCameraOpticalFramesAtZeroConfiguration) {
  expect_near(position_in_base("head_front_camera_rgb_optical_frame", {}), {0.2158, 0.022, 1.0442},
              kFactsTolerance);
  expect_near(position_in_base("head_front_camera_depth_optical_frame", {}),
              {0.2158, 0.047, 1.0442}, kFactsTolerance);
}

TEST(FkFacts, HomePoseGraspFrames) {
  expect_near(position_in_base("gripper_left_grasping_frame", home_pose("left")),
              {0.174, 0.221, 0.691}, kFactsTolerance);
  expect_near(position_in_base("gripper_right_grasping_frame", home_pose("right")),
              {0.173, -0.218, 0.691}, kFactsTolerance);
}

TEST(FkFacts, HomePoseGripperLinks) {
  // The facts give these to the millimetre in x and z but only to 0.01 m in y ("±0.22");
  // FK of the MuJoCo Menagerie body chain gives the same y as ours (0.2268 / −0.2241).
  const auto check = [](std::string_view link, std::string_view side, double y) {
    const Eigen::Vector3d p = position_in_base(link, home_pose(side));
    EXPECT_NEAR(p.x(), 0.158, kFactsTolerance);
    EXPECT_NEAR(p.y(), y, 0.0075);
    EXPECT_NEAR(p.z(), 0.572, kFactsTolerance);
  };
  check("gripper_left_link", "left", 0.22);
  check("gripper_right_link", "right", -0.22);
}

TEST(FkFacts, ZeroConfigurationArmsStickOutSideways) {
  expect_near(position_in_base("gripper_left_grasping_frame", {}), {-0.0544, 1.1351, 0.6642},
              kFactsTolerance);
  expect_near(position_in_base("gripper_right_grasping_frame", {}), {-0.0574, -1.1351, 0.6642},
              kFactsTolerance);
  expect_near(position_in_base("arm_left_1_link", {}), {-0.0364, 0.19, 0.6952}, kFactsTolerance);
  expect_near(position_in_base("arm_right_2_link", {}), {-0.0559, -0.315, 0.6642}, kFactsTolerance);
}

// Facts §1.4: the same joint values on both arms give mirror-image poses (y → −y), exact to
// within the 3 mm asymmetry the facts describe.
TEST(FkFacts, LeftAndRightArmsMirror) {
  std::mt19937_64 rng(7);
  const Chain left = tiago_model().chain("base_footprint", "gripper_left_grasping_frame");
  const Chain right = tiago_model().chain("base_footprint", "gripper_right_grasping_frame");
  for (int trial = 0; trial < 200; ++trial) {
    const JointVector q = testing::random_configuration(left, rng);
    Pose X_left, X_right;
    left.forward(q, X_left);
    right.forward(q, X_right);
    const Eigen::Vector3d mirrored(X_right.translation().x(), -X_right.translation().y(),
                                   X_right.translation().z());
    EXPECT_LT((X_left.translation() - mirrored).norm(), 0.0035) << "trial " << trial;
  }
}

TEST(FkFacts, NamedChainsHaveTheExpectedDof) {
  EXPECT_EQ(named_chain(tiago_model(), "left_arm").dof(), 7);
  EXPECT_EQ(named_chain(tiago_model(), "right_grasp").dof(), 7);
  EXPECT_EQ(named_chain(tiago_model(), "left_body").dof(), 8);
  EXPECT_EQ(named_chain(tiago_model(), "head_camera").dof(), 3);
  EXPECT_EQ(named_chain(tiago_model(), "right_body").joint_names().front(), "torso_lift_joint");
  EXPECT_THROW((void)named_chain(tiago_model(), "third_arm"), std::invalid_argument);
}

TEST(FkFacts, ASideAndAKindNameTheChainOfThatSide) {
  EXPECT_EQ(named_chain(tiago_model(), core::Side::left, "grasp").joint_names().front(),
            "arm_left_1_joint");
  EXPECT_EQ(named_chain(tiago_model(), core::Side::right, "body").joint_names().back(),
            "arm_right_7_joint");
  EXPECT_THROW((void)named_chain(tiago_model(), core::Side::left, "leg"), std::invalid_argument);
}

}  // namespace
}  // namespace bodyfollow::kinematics
