// Where the left hand can hold a carried object level close to the body (docs/study-experiments.md,
// coupled driving backward with a loaded hand): for grasp-frame positions in base_footprint near
// the body, whether the 7-DoF left arm ("left_grasp", from torso_lift_link) reaches a level hand
// pointing forward, or turned outward about the vertical (which keeps a held bottle upright),
// with the torso lift fixed at 0.20 m as it is while driving. One-shot solves
// (IkSolver::solve, 20,000 iterations) from a bent-elbow seed.
//   carry_reach
#include <Eigen/Geometry>
#include <cstdio>

#include "bodyfollow/kinematics/ik_solver.hpp"
#include "bodyfollow/kinematics/named_chains.hpp"
#include "bodyfollow/kinematics/robot_model.hpp"
#include "bodyfollow/sim/robot_mjcf.hpp"

int main() {
  using namespace bodyfollow;
  constexpr double kTorso = 0.20;
  constexpr double kPi = 3.141592653589793;
  const auto model =
      kinematics::RobotModel::from_urdf_file(sim::robot_urdf_path(BODYFOLLOW_SOURCE_DIR));
  // base_footprint -> torso_lift_link at this torso height: the 8-DoF chain's tip pose times
  // the inverse of the 7-DoF chain's, at the same arm joints.
  const kinematics::Chain body = kinematics::named_chain(model, "left_body");
  const kinematics::Chain arm = kinematics::named_chain(model, "left_grasp");
  kinematics::JointVector q_body = kinematics::JointVector::Zero(body.dof());
  q_body[0] = kTorso;
  kinematics::Pose X_B_G, X_T_G;
  body.forward(q_body, X_B_G);
  arm.forward(kinematics::JointVector::Zero(arm.dof()), X_T_G);
  const kinematics::Pose X_T_B = (X_B_G * X_T_G.inverse()).inverse();

  kinematics::IkConfig config;
  config.max_iterations = 20000;
  kinematics::IkSolver ik(arm, config);
  kinematics::JointVector seed = kinematics::JointVector::Zero(arm.dof());
  seed[0] = 0.3;
  seed[3] = 1.5;  // elbow bent
  std::printf("left hand level, torso %.2f m; per x ahead of the base centre (m): ok/--\n", kTorso);
  for (const double yaw_deg : {0.0, 30.0, 45.0}) {
    for (const double z : {0.85, 0.95, 1.05, 1.15}) {
      for (const double y : {0.20, 0.30, 0.38}) {
        std::printf("yaw out %2.0f deg z %.2f y %+.2f:", yaw_deg, z, y);
        for (double x = 0.0; x <= 0.301; x += 0.05) {
          kinematics::Pose X = kinematics::Pose::Identity();
          X.linear() =
              Eigen::AngleAxisd(yaw_deg * kPi / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
          X.translation() = Eigen::Vector3d(x, y, z);
          const kinematics::IkResult r = ik.solve(X_T_B * X, seed);
          std::printf(" %.2f:%s", x, r.solved() ? "ok" : "--");
        }
        std::printf("\n");
      }
    }
  }
  return 0;
}
