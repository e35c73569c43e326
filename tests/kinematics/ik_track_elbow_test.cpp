// Tracking through the straight arm: the elbow keeps to the side of it with the room to
// follow (docs/ik.md, "Teleoperation tracking", step 4).
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "allocation_counter.hpp"
#include "bodyfollow/kinematics/ik_solver.hpp"
#include "bodyfollow/kinematics/named_chains.hpp"
#include "ik_test_helpers.hpp"
#include "test_model.hpp"

namespace bodyfollow::kinematics {
namespace {

constexpr double kDt = 0.01;       // 100 Hz
constexpr int kStepsPerKnot = 25;  // as sampled from the benchmark's path

using testing::fk;
using testing::iterations;

// right_arm joints every 25 steps of the IK benchmark's tracking path 17 of seed 10 (`bodyfollow
// bench ik --seed 10`), steps 960-1460: the elbow (arm_4, 4th column) straightens from 0.36 rad
// to 0.05 rad, about the straight arm, and bends again to 0.50 rad. The path between the knots
// is taken straight.
const std::vector<std::array<double, 7>>& knots() {
  static const std::vector<std::array<double, 7>> all = {
      {0.889723, 0.0929954, 0.97503, 0.360091, -0.410119, -0.0554321, -0.251333},
      {0.880063, 0.0741639, 0.928584, 0.322287, -0.418245, -0.0706377, -0.310037},
      {0.860101, 0.0550922, 0.887936, 0.274284, -0.432737, -0.0959724, -0.368563},
      {0.830621, 0.0379018, 0.853349, 0.220754, -0.451139, -0.130046, -0.423323},
      {0.792903, 0.024692, 0.824882, 0.16705, -0.470661, -0.170814, -0.471747},
      {0.74866, 0.0172776, 0.802412, 0.118672, -0.488389, -0.215707, -0.512522},
      {0.699948, 0.016955, 0.785671, 0.0807219, -0.501514, -0.261791, -0.545682},
      {0.649066, 0.024324, 0.774278, 0.0573792, -0.507545, -0.305961, -0.572506},
      {0.598438, 0.0391879, 0.767775, 0.0514759, -0.504506, -0.345144, -0.595273},
      {0.550486, 0.0605436, 0.765668, 0.0641951, -0.491094, -0.376506, -0.616882},
      {0.507518, 0.0866637, 0.767462, 0.0949341, -0.466799, -0.397644, -0.640397},
      {0.471601, 0.115263, 0.772688, 0.141344, -0.43196, -0.406751, -0.668562},
      {0.444467, 0.14373, 0.780932, 0.199544, -0.387764, -0.402749, -0.703369},
      {0.427424, 0.169396, 0.791851, 0.264488, -0.336194, -0.385364, -0.745714},
      {0.421293, 0.189817, 0.805185, 0.330451, -0.279909, -0.355163, -0.795185},
      {0.426372, 0.203027, 0.820759, 0.391584, -0.222084, -0.313524, -0.850035},
      {0.442424, 0.207743, 0.83848, 0.442483, -0.166206, -0.262553, -0.907308},
      {0.468696, 0.203493, 0.858323, 0.47872, -0.115845, -0.204961, -0.963132},
      {0.503956, 0.190656, 0.88031, 0.49727, -0.0744193, -0.143885, -1.01314},
      {0.546567, 0.170404, 0.904493, 0.496814, -0.0449616, -0.0826942, -1.05294},
      {0.594568, 0.144566, 0.930923, 0.47786, -0.0299042, -0.0247656, -1.07865},
  };
  return all;
}

struct Followed {
  int steps = 0;
  int solved = 0;
  double lowest_elbow = 10.0;   // rad
  std::size_t allocations = 0;  // in the tracking steps
};

Followed follow(const IkConfig& config) {
  const Chain chain = named_chain(testing::tiago_model(), "right_arm");
  IkSolver solver(chain, config);
  const auto joints = [](const std::array<double, 7>& k) {
    return JointVector(Eigen::Map<const Eigen::Matrix<double, 7, 1>>(k.data()));
  };
  Followed out;
  // Where the tracker was at step 960 in that run: the path's pose, its self-motion elsewhere
  // (arm_3 1.15 against the path's 0.98).
  JointVector q = joints({0.880767, 0.063441, 1.14881, 0.349872, -0.50827, -0.0250646, 0.0197882});
  for (std::size_t k = 1; k < knots().size(); ++k) {
    const JointVector from = joints(knots()[k - 1]);
    const JointVector to = joints(knots()[k]);
    for (int step = 1; step <= kStepsPerKnot; ++step) {
      const JointVector q_path = from + (static_cast<double>(step) / kStepsPerKnot) * (to - from);
      const Pose X_RG = fk(chain, q_path);
      IkResult r;
      {
        const testing::AllocationScope scope;
        r = solver.track(X_RG, q, kDt, iterations(60));
        out.allocations += scope.allocations();
      }
      testing::expect_within_limits_and_speed(chain, q, r.q, kDt, out.steps);
      out.solved += r.solved() ? 1 : 0;
      out.lowest_elbow = std::min(out.lowest_elbow, r.q[3]);
      ++out.steps;
      q = r.q;
    }
  }
  return out;
}

TEST(IkTrack, AtTheStraightArmTheElbowKeepsToTheSideWithRoom) {
  const Followed f = follow(IkConfig{});
  EXPECT_EQ(f.solved, f.steps);
  EXPECT_GT(f.lowest_elbow, 0.0);  // never bent toward its lower limit
  EXPECT_EQ(f.allocations, 0u);    // the elbow's extra run too (it runs at control rate)
}

// Without it (elbow_straight_band 0, the behaviour before) the elbow bends the other way at
// the straight arm, down to its margin (-0.29 rad) or just past it (the soft margins), and then
// the path's targets are out of reach within the velocity limits: what the test above guards
// against.
TEST(IkTrack, WithoutTheElbowRuleItBendsTowardItsLowerLimit) {
  IkConfig config;
  config.teleop.elbow_straight_band = 0.0;
  const Followed f = follow(config);
  EXPECT_LT(f.lowest_elbow, -0.2);
  EXPECT_LT(f.solved, f.steps);
}

}  // namespace
}  // namespace bodyfollow::kinematics
