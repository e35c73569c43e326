// `bodyfollow bench kinematics`: FK + Jacobian of a 7-DoF chain, ours vs KDL
// (ChainFkSolverPos_recursive + ChainJntToJacSolver), in the same run on the same inputs.
#include <cstdio>
#include <iostream>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <nlohmann/json.hpp>
#include <random>

#include "bodyfollow/bench/bench.hpp"
#include "bodyfollow/bench/harness.hpp"
#include "bodyfollow/bench/kdl_reference.hpp"
#include "bodyfollow/kinematics/named_chains.hpp"
#include "data_paths.hpp"

namespace bodyfollow::bench {
namespace {

struct KinematicsBenchOptions {
  std::string urdf = app::default_urdf().string();
  std::string chain = "right_arm";
  int batches = 200;
  int calls = 2000;
  bool json = false;
};

void run_kinematics_bench(const KinematicsBenchOptions& options) {
  const auto model = kinematics::RobotModel::from_urdf_file(options.urdf);
  const kinematics::Chain chain = kinematics::named_chain(model, options.chain);
  const auto spec = *kinematics::find_chain_spec(options.chain);
  const KDL::Chain kdl_chain = make_kdl_chain(model, spec.root, spec.tip);
  KDL::ChainFkSolverPos_recursive kdl_fk(kdl_chain);
  KDL::ChainJntToJacSolver kdl_jac(kdl_chain);

  // The same 1024 seeded random configurations for both, cycled through.
  constexpr int kConfigs = 1024;
  std::mt19937_64 rng(1);
  std::vector<kinematics::JointVector> configs;
  std::vector<KDL::JntArray> kdl_configs;
  for (int c = 0; c < kConfigs; ++c) {
    kinematics::JointVector q(chain.dof());
    KDL::JntArray q_kdl(static_cast<unsigned>(chain.dof()));
    for (int i = 0; i < chain.dof(); ++i) {
      const auto& l = chain.limits()[static_cast<std::size_t>(i)];
      q[i] = std::uniform_real_distribution<double>(l.lower, l.upper)(rng);
      q_kdl(static_cast<unsigned>(i)) = q[i];
    }
    configs.push_back(q);
    kdl_configs.push_back(q_kdl);
  }

  kinematics::Pose X;
  kinematics::Jacobian J;
  KDL::Frame X_kdl;
  KDL::Jacobian J_kdl(static_cast<unsigned>(chain.dof()));
  const auto ours = [&](int i) {
    chain.forward_and_jacobian(configs[static_cast<std::size_t>(i % kConfigs)], X, J);
    keep(X);
    keep(J);
  };
  const auto kdl = [&](int i) {
    const auto& q = kdl_configs[static_cast<std::size_t>(i % kConfigs)];
    kdl_fk.JntToCart(q, X_kdl);
    kdl_jac.JntToJac(q, J_kdl);
    keep(X_kdl);
    keep(J_kdl);
  };
  // Interleave the two, batch by batch, so both see the same machine noise.
  std::vector<double> ours_ns, kdl_ns;
  for (int b = 0; b < options.batches; ++b) {
    const auto a = sample_ns_per_call(ours, 1, options.calls);
    const auto k = sample_ns_per_call(kdl, 1, options.calls);
    ours_ns.push_back(a.front());
    kdl_ns.push_back(k.front());
  }
  const double ours_median = median(ours_ns);
  const double kdl_median = median(kdl_ns);
  const double speedup = kdl_median / ours_median;

  if (options.json) {
    nlohmann::json out{{"chain", options.chain},
                       {"dof", chain.dof()},
                       {"ours_ns", ours_median},
                       {"kdl_ns", kdl_median},
                       {"speedup", speedup},
                       {"ours_p99_ns", quantile(ours_ns, 0.99)},
                       {"kdl_p99_ns", quantile(kdl_ns, 0.99)},
                       {"batches", options.batches},
                       {"calls_per_batch", options.calls}};
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::printf("FK + Jacobian, chain %s (%d DoF), median of %d batches x %d calls\n",
              options.chain.c_str(), chain.dof(), options.batches, options.calls);
  std::printf("  %-44s %8.1f ns  (p99 %.1f)\n", "ours (Chain::forward_and_jacobian)", ours_median,
              quantile(ours_ns, 0.99));
  std::printf("  %-44s %8.1f ns  (p99 %.1f)\n", "KDL (FkSolverPos_recursive + JntToJac)",
              kdl_median, quantile(kdl_ns, 0.99));
  std::printf("  speedup %.2fx  (goal: ours <= 1000 ns and >= 3x faster)\n", speedup);
}

}  // namespace

void add_kinematics_bench(CLI::App& bench) {
  auto options = std::make_shared<KinematicsBenchOptions>();
  auto* cmd = bench.add_subcommand(
      "kinematics", "FK + geometric Jacobian of a chain: ours vs KDL in the same run");
  cmd->add_option("--chain", options->chain, "Named chain (see `bodyfollow robot info`)")
      ->capture_default_str();
  cmd->add_option("--urdf", options->urdf, "Robot model")->capture_default_str();
  cmd->add_option("--batches", options->batches, "Timed batches (median reported)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--calls", options->calls, "Calls per batch")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  cmd->add_flag("--json", options->json, "Print JSON: {ours_ns, kdl_ns, speedup, ...}");
  cmd->callback([options] { run_kinematics_bench(*options); });
}

}  // namespace bodyfollow::bench
