// `bodyfollow robot info` and `bodyfollow robot fk`: inspect the robot model.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "bodyfollow/kinematics/named_chains.hpp"
#include "commands.hpp"
#include "data_paths.hpp"

namespace bodyfollow::app {
namespace {

const char* type_name(kinematics::JointType t) {
  switch (t) {
    case kinematics::JointType::revolute: return "revolute";
    case kinematics::JointType::continuous: return "continuous";
    case kinematics::JointType::prismatic: return "prismatic";
    case kinematics::JointType::fixed: return "fixed";
  }
  return "?";
}

struct RobotOptions {
  std::string urdf;
  bool json = false;
  bool all_joints = false;
  std::string chain = "right_grasp";
  std::string root, tip;
  std::vector<double> q;
};

kinematics::RobotModel load_model(const RobotOptions& o) {
  return kinematics::RobotModel::from_urdf_file(o.urdf.empty() ? default_urdf()
                                                              : std::filesystem::path(o.urdf));
}

void print_info(const RobotOptions& o) {
  const kinematics::RobotModel model = load_model(o);
  double mass = 0.0;
  for (const auto& link : model.links()) mass += link.mass;
  if (o.json) {
    nlohmann::json joints = nlohmann::json::array();
    for (const auto& j : model.joints()) {
      if (j.type == kinematics::JointType::fixed && !o.all_joints) continue;
      nlohmann::json entry{{"name", j.name}, {"type", type_name(j.type)},
                           {"parent", j.parent_link}, {"child", j.child_link}};
      if (j.type != kinematics::JointType::fixed) {
        entry["velocity"] = j.limits.velocity;
        entry["effort"] = j.limits.effort;
        if (std::isfinite(j.limits.lower)) entry["lower"] = j.limits.lower;
        if (std::isfinite(j.limits.upper)) entry["upper"] = j.limits.upper;
      }
      joints.push_back(entry);
    }
    nlohmann::json chains = nlohmann::json::array();
    for (const auto& spec : kinematics::kNamedChains) {
      const auto chain = model.chain(spec.root, spec.tip);
      chains.push_back({{"name", spec.name}, {"root", spec.root}, {"tip", spec.tip},
                        {"dof", chain.dof()}, {"joints", chain.joint_names()}});
    }
    std::cout << nlohmann::json{{"robot", model.name()},
                                {"links", model.links().size()},
                                {"joints", model.joints().size()},
                                {"movable_joints", model.movable_joints().size()},
                                {"mass_kg", mass},
                                {"joint_list", joints},
                                {"chains", chains}}
                     .dump(2)
              << "\n";
    return;
  }
  std::printf("robot %s: %zu links, %zu joints (%zu movable), total mass %.2f kg\n\n",
              model.name().c_str(), model.links().size(), model.joints().size(),
              model.movable_joints().size(), mass);
  std::printf("%-34s %-10s %10s %10s %9s %8s\n", "joint", "type", "lower", "upper", "velocity",
              "effort");
  for (const auto& j : model.joints()) {
    if (j.type == kinematics::JointType::fixed && !o.all_joints) continue;
    std::printf("%-34s %-10s %10.4f %10.4f %9.3f %8.1f\n", j.name.c_str(), type_name(j.type),
                j.limits.lower, j.limits.upper, j.limits.velocity, j.limits.effort);
  }
  std::printf("\n(units: rad, rad/s, N·m for revolute; m, m/s, N for prismatic)\n\n");
  std::printf("%-12s %-4s %-18s -> %s\n", "chain", "dof", "root", "tip");
  for (const auto& spec : kinematics::kNamedChains) {
    const auto chain = model.chain(spec.root, spec.tip);
    std::printf("%-12s %-4d %-18s -> %s\n", std::string(spec.name).c_str(), chain.dof(),
                std::string(spec.root).c_str(), std::string(spec.tip).c_str());
  }
}

void print_fk(const RobotOptions& o) {
  const kinematics::RobotModel model = load_model(o);
  const kinematics::Chain chain = o.root.empty() && o.tip.empty()
                                      ? kinematics::named_chain(model, o.chain)
                                      : model.chain(o.root.empty() ? model.root_link() : o.root,
                                                    o.tip);
  kinematics::JointVector q = kinematics::JointVector::Zero(chain.dof());
  if (!o.q.empty()) {
    if (static_cast<int>(o.q.size()) != chain.dof()) {
      std::ostringstream msg;
      msg << "--q: expected " << chain.dof() << " joint values for chain " << chain.root()
          << " -> " << chain.tip() << " (";
      for (std::size_t i = 0; i < chain.joint_names().size(); ++i) {
        msg << (i ? ", " : "") << chain.joint_names()[i];
      }
      msg << "), got " << o.q.size();
      throw std::invalid_argument(msg.str());
    }
    for (int i = 0; i < chain.dof(); ++i) q[i] = o.q[static_cast<std::size_t>(i)];
  }
  if (!chain.within_limits(q)) {
    std::fprintf(stderr, "bodyfollow: warning: joint values outside the model's limits\n");
  }
  kinematics::Pose X;
  kinematics::Jacobian J;
  chain.forward_and_jacobian(q, X, J);
  const Eigen::Quaterniond quat(X.linear());
  const auto m = kinematics::manipulability(J);
  const Eigen::Vector3d p = X.translation();
  if (o.json) {
    std::cout << nlohmann::json{{"root", chain.root()},
                                {"tip", chain.tip()},
                                {"joints", chain.joint_names()},
                                {"q", std::vector<double>(q.data(), q.data() + q.size())},
                                {"position_m", {p.x(), p.y(), p.z()}},
                                {"quaternion_wxyz", {quat.w(), quat.x(), quat.y(), quat.z()}},
                                {"sigma_min", m.sigma_min},
                                {"condition", m.condition},
                                {"yoshikawa", m.yoshikawa}}
                     .dump(2)
              << "\n";
    return;
  }
  std::printf("%s -> %s (%d DoF)\n", chain.root().c_str(), chain.tip().c_str(), chain.dof());
  for (int i = 0; i < chain.dof(); ++i) {
    std::printf("  %-28s % .4f\n", chain.joint_names()[static_cast<std::size_t>(i)].c_str(), q[i]);
  }
  std::printf("position    [m]  % .5f % .5f % .5f\n", p.x(), p.y(), p.z());
  std::printf("quaternion  wxyz % .5f % .5f % .5f % .5f\n", quat.w(), quat.x(), quat.y(),
              quat.z());
  std::printf("manipulability   sigma_min %.4g, condition %.4g, yoshikawa %.4g\n", m.sigma_min,
              m.condition, m.yoshikawa);
}

}  // namespace

void add_robot_commands(CLI::App& app) {
  auto options = std::make_shared<RobotOptions>();
  auto* robot = app.add_subcommand("robot", "Inspect the robot model: joints, limits, chains, FK");
  robot->require_subcommand(1);
  robot->add_option("--urdf", options->urdf,
                    "Robot model (default: models/tiago_dual_omni/tiago_dual_omni.urdf)");

  auto* info = robot->add_subcommand("info", "List joints with limits, and the named chains");
  info->add_flag("--json", options->json, "Print JSON");
  info->add_flag("--all", options->all_joints, "Include fixed joints");
  info->callback([options] { print_info(*options); });

  auto* fk = robot->add_subcommand(
      "fk",
      "Forward kinematics of a chain: tip pose and manipulability.\n"
      "Example: bodyfollow robot fk --chain right_grasp --q -1.1 1.4679 2.714 1.7095 -1.5708 "
      "1.3898 0");
  fk->add_option("--chain", options->chain, "Named chain (bodyfollow robot info lists them)")
      ->capture_default_str();
  fk->add_option("--root", options->root, "Root link (with --tip, instead of --chain)");
  fk->add_option("--tip", options->tip, "Tip link (any link of the model)");
  fk->add_option("--q", options->q, "Joint values in chain order (rad or m); default all zero");
  fk->add_flag("--json", options->json, "Print JSON");
  fk->callback([options] { print_fk(*options); });
}

}  // namespace bodyfollow::app
