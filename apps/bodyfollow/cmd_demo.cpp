// `bodyfollow demo`: the main job. Until the simulator lands this is a kinematics demo:
// it sweeps both arms from the home pose towards an outstretched reach and reports FK and
// manipulability along the way, writing a JSON summary.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "bodyfollow/kinematics/named_chains.hpp"
#include "commands.hpp"
#include "data_paths.hpp"

namespace bodyfollow::app {
namespace {

struct DemoOptions {
  std::string out = "out/demo";
  int steps = 11;
};

// Facts §6: TIAGo++ home (torso 0.15, the same values on both arms) and "reach_max".
constexpr std::array<double, 8> kHome{0.15, -1.1, 1.4679, 2.714, 1.7095, -1.5708, 1.3898, 0.0};
constexpr std::array<double, 8> kReach{0.35, 0.9008, -1.08, 1.1101, 0.2261, -1.7002, 0.6149, 0.0};

void run_demo(const DemoOptions& o) {
  const auto model = kinematics::RobotModel::from_urdf_file(default_urdf());
  nlohmann::json summary{{"robot", model.name()}, {"steps", o.steps}};
  std::printf("bodyfollow demo (kinematics): both arms from home to reach_max, %d steps\n",
              o.steps);
  std::printf("%5s  %-6s %28s %10s\n", "s", "arm", "grasp frame in base [m]", "condition");
  for (const char* side : {"left", "right"}) {
    const auto chain = kinematics::named_chain(model, std::string(side) + "_body");
    nlohmann::json samples = nlohmann::json::array();
    for (int k = 0; k < o.steps; ++k) {
      const double s = o.steps > 1 ? static_cast<double>(k) / (o.steps - 1) : 0.0;
      kinematics::JointVector q(chain.dof());
      for (int i = 0; i < chain.dof(); ++i) {
        const auto j = static_cast<std::size_t>(i);
        q[i] = (1.0 - s) * kHome[j] + s * kReach[j];
      }
      kinematics::Pose X;
      kinematics::Jacobian J;
      chain.forward_and_jacobian(q, X, J);
      const auto m = kinematics::manipulability(J);
      const Eigen::Vector3d p = X.translation();
      std::printf("%5.2f  %-6s %9.4f %9.4f %9.4f %10.2f\n", s, side, p.x(), p.y(), p.z(),
                  m.condition);
      samples.push_back({{"s", s}, {"position_m", {p.x(), p.y(), p.z()}},
                         {"condition", m.condition}, {"yoshikawa", m.yoshikawa}});
    }
    summary[side] = samples;
  }
  std::filesystem::create_directories(o.out);
  const auto path = std::filesystem::path(o.out) / "summary.json";
  std::ofstream(path) << summary.dump(2) << "\n";
  std::printf("wrote %s\n", path.string().c_str());
}

}  // namespace

void add_demo_command(CLI::App& app) {
  auto options = std::make_shared<DemoOptions>();
  auto* demo = app.add_subcommand(
      "demo", "The main job: a short demonstration that writes its results to --out");
  demo->add_option("--out", options->out, "Output folder")->capture_default_str();
  demo->add_option("--steps", options->steps, "Samples along the motion")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  demo->callback([options] { run_demo(*options); });
}

}  // namespace bodyfollow::app
