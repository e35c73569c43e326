// Where the right hand can pinch from above (docs/participants.md, the cloth's pinch grasp):
// for grasp-frame heights and lateral offsets in base_footprint, which distances ahead the
// 8-DoF chain (torso lift + right arm, "right_body") reaches with the hand pointing straight
// down and its fingers closing along the heading, and the torso lift that solution uses.
// One-shot solves (IkSolver::solve, the default budget) from a seed with the torso mid-way.
//   pinch_reach
#include <Eigen/Geometry>
#include <cstdio>

#include "bodyfollow/kinematics/ik_solver.hpp"
#include "bodyfollow/kinematics/named_chains.hpp"
#include "bodyfollow/kinematics/robot_model.hpp"
#include "bodyfollow/sim/robot_mjcf.hpp"

int main() {
  using namespace bodyfollow;
  const auto model =
      kinematics::RobotModel::from_urdf_file(sim::robot_urdf_path(BODYFOLLOW_SOURCE_DIR));
  kinematics::IkSolver ik(kinematics::named_chain(model, "right_body"));
  kinematics::JointVector seed = kinematics::JointVector::Zero(8);
  seed[0] = 0.2;  // torso
  seed[1] = 0.3;
  seed[4] = 1.5;  // elbow bent
  std::printf("grasp frame pointing down; per x ahead (m): ok/-- and the solution's torso (m)\n");
  for (const double z : {0.60, 0.85, 0.95, 1.15}) {
    for (const double y : {-0.10, -0.15, -0.25}) {
      std::printf("z %.2f y %+.2f:", z, y);
      for (double x = 0.45; x <= 0.851; x += 0.05) {
        kinematics::Pose X = kinematics::Pose::Identity();
        X.linear().col(0) = Eigen::Vector3d(0.0, 0.0, -1.0);  // approach: down
        X.linear().col(1) = Eigen::Vector3d(1.0, 0.0, 0.0);   // closing: along the heading
        X.linear().col(2) = Eigen::Vector3d(0.0, -1.0, 0.0);
        X.translation() = Eigen::Vector3d(x, y, z);
        const kinematics::IkResult r = ik.solve(X, seed);
        std::printf(" %.2f:%s%.2f", x, r.solved() ? "ok" : "--", r.q[0]);
      }
      std::printf("\n");
    }
  }
  return 0;
}
