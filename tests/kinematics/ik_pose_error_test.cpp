// The 6-D pose error: rotation vector at every angle, and agreement with KDL::diff.
#include <gtest/gtest.h>
#include <kdl/frames.hpp>

#include <cmath>
#include <random>

#include "bodyfollow/kinematics/ik_pose_error.hpp"

namespace bodyfollow::kinematics {
namespace {

Pose pose(const Eigen::Vector3d& p, const Eigen::AngleAxisd& rotation) {
  Pose X = Pose::Identity();
  X.linear() = rotation.toRotationMatrix();
  X.translation() = p;
  return X;
}

TEST(IkPoseError, IsZeroForEqualPoses) {
  const Pose X =
      pose({0.3, -0.2, 0.9}, Eigen::AngleAxisd(1.1, Eigen::Vector3d(1, 2, 3).normalized()));
  const PoseError e = pose_error(X, X);
  EXPECT_LT(e.max_component(), 1e-15);
}

TEST(IkPoseError, GivesTheRotationVectorFromTinyAnglesToNearlyPi) {
  const Eigen::Vector3d axis = Eigen::Vector3d(-0.4, 0.8, 0.2).normalized();
  const Pose X_RT = pose({0.1, 0.2, 0.3}, Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  for (const double angle : {1e-12, 1e-7, 1e-3, 0.5, 2.0, 3.0, 3.14159}) {
    // Goal = the reached pose turned by `angle` about `axis` (in R) and shifted.
    Pose X_RG = X_RT;
    X_RG.linear() = Eigen::AngleAxisd(angle, axis).toRotationMatrix() * X_RT.linear();
    X_RG.translation() += Eigen::Vector3d(0.01, -0.02, 0.03);
    const PoseError e = pose_error(X_RG, X_RT);
    EXPECT_NEAR((e.orientation - angle * axis).norm(), 0.0, 1e-9 * std::max(1.0, angle))
        << "angle " << angle;
    EXPECT_NEAR((e.position - Eigen::Vector3d(0.01, -0.02, 0.03)).norm(), 0.0, 1e-15);
  }
}

TEST(IkPoseError, AgreesWithKdlDiff) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  // One draw per statement: the order of arguments' evaluation is unspecified.
  const auto random4 = [&] {
    Eigen::Vector4d v;
    for (int i = 0; i < 4; ++i) v[i] = u(rng);
    return v;
  };
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Quaterniond qa(random4().normalized());
    const Eigen::Quaterniond qb(random4().normalized());
    Pose A = Pose::Identity();
    Pose B = Pose::Identity();
    A.linear() = qa.toRotationMatrix();
    B.linear() = qb.toRotationMatrix();
    A.translation() = random4().head<3>();
    B.translation() = random4().head<3>();
    const auto to_kdl = [](const Pose& X) {
      const Eigen::Matrix3d& R = X.linear();
      return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0),
                                      R(2, 1), R(2, 2)),
                        KDL::Vector(X.translation().x(), X.translation().y(), X.translation().z()));
    };
    // KDL::diff(reached, goal) is the twist from reached to goal, in the base frame.
    const KDL::Twist t = KDL::diff(to_kdl(B), to_kdl(A));
    const PoseError e = pose_error(A, B);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(e.position[i], t.vel(i), 1e-12);
      EXPECT_NEAR(e.orientation[i], t.rot(i), 1e-9);
    }
  }
}

}  // namespace
}  // namespace bodyfollow::kinematics
