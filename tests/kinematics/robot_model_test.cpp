// Loading the robot description: structure, limits, and clear errors on bad input.
#include <gtest/gtest.h>

#include "test_model.hpp"

namespace bodyfollow::kinematics {
namespace {

TEST(RobotModel, LoadsTheShippedTiagoDualOmni) {
  const RobotModel& model = testing::tiago_model();
  EXPECT_EQ(model.root_link(), "base_footprint");
  for (const char* joint : {"torso_lift_joint", "head_1_joint", "head_2_joint", "arm_left_1_joint",
                            "arm_right_7_joint", "gripper_left_right_finger_joint",
                            "gripper_right_left_finger_joint", "wheel_front_left_joint"}) {
    EXPECT_TRUE(model.joint_index(joint).has_value()) << joint;
  }
  for (const char* link : {"base_link", "base_front_laser_link", "base_rear_laser_link",
                           "head_front_camera_rgb_optical_frame", "wrist_left_ft_link",
                           "gripper_right_grasping_frame", "arm_left_tool_link"}) {
    EXPECT_TRUE(model.link_index(link).has_value()) << link;
  }
}

TEST(RobotModel, JointLimitsFromTheFacts) {
  const RobotModel& model = testing::tiago_model();
  const auto limits = [&](const char* name) {
    return model.joints()[static_cast<std::size_t>(*model.joint_index(name))].limits;
  };
  EXPECT_DOUBLE_EQ(limits("torso_lift_joint").lower, 0.0);
  EXPECT_DOUBLE_EQ(limits("torso_lift_joint").upper, 0.35);
  EXPECT_DOUBLE_EQ(limits("torso_lift_joint").velocity, 0.07);
  EXPECT_NEAR(limits("head_1_joint").upper, 1.3090, 1e-4);
  EXPECT_NEAR(limits("head_2_joint").lower, -1.0472, 1e-4);
  EXPECT_NEAR(limits("arm_right_3_joint").upper, 3.9270, 1e-4);
  EXPECT_NEAR(limits("arm_left_6_joint").upper, 1.4137, 1e-4);
  EXPECT_DOUBLE_EQ(limits("gripper_left_left_finger_joint").upper, 0.045);
}

TEST(RobotModel, TotalMassNearTheFacts) {
  double total = 0.0;
  for (const LinkInfo& link : testing::tiago_model().links()) total += link.mass;
  EXPECT_NEAR(total, 87.5, 1.0);  // facts §2.1: ≈ 87.2 kg, 87.8 with lasers/antennas/IMU
}

TEST(RobotModel, ChainErrorsNameTheProblem) {
  const RobotModel& model = testing::tiago_model();
  try {
    (void)model.chain("torso_lift_link", "no_such_link");
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_link"), std::string::npos);
  }
  try {
    (void)model.chain("arm_left_tool_link", "torso_lift_link");
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not an ancestor"), std::string::npos);
  }
}

TEST(RobotModel, BadFilesAreReportedWithTheirName) {
  EXPECT_THROW((void)RobotModel::from_urdf_file("/nonexistent/robot.urdf"), std::runtime_error);
  try {
    (void)RobotModel::from_urdf_string("<robot name='x'><link name='a'/>", "broken.urdf");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("broken.urdf"), std::string::npos);
  }
  const char* inverted = R"(<robot name="r"><link name="a"/><link name="b"/>
    <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="1" upper="-1" velocity="1" effort="1"/></joint></robot>)";
  EXPECT_THROW((void)RobotModel::from_urdf_string(inverted, "inverted.urdf"), std::runtime_error);
}

TEST(RobotModel, FoldsFixedJointsIntoTheChain) {
  const char* urdf = R"(<robot name="r"><link name="a"/><link name="b"/><link name="c"/>
    <link name="d"/>
    <joint name="f" type="fixed"><parent link="a"/><child link="b"/><origin xyz="1 0 0"/></joint>
    <joint name="j" type="revolute"><parent link="b"/><child link="c"/><axis xyz="0 0 1"/>
      <limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
    <joint name="g" type="fixed"><parent link="c"/><child link="d"/><origin xyz="0 2 0"/></joint>
    </robot>)";
  const RobotModel model = RobotModel::from_urdf_string(urdf, "folded.urdf");
  const Chain chain = model.chain("a", "d");
  ASSERT_EQ(chain.dof(), 1);
  Pose X;
  chain.forward(JointVector::Constant(1, M_PI / 2), X);
  EXPECT_TRUE(X.translation().isApprox(Eigen::Vector3d(-1.0, 0.0, 0.0), 1e-12));
}

}  // namespace
}  // namespace bodyfollow::kinematics
