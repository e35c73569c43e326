#include "bodyfollow/kinematics/named_chains.hpp"

#include <stdexcept>
#include <string>

namespace bodyfollow::kinematics {

Chain named_chain(const RobotModel& model, std::string_view name) {
  if (const auto spec = find_chain_spec(name)) return model.chain(spec->root, spec->tip);
  std::string valid;
  for (const ChainSpec& spec : kNamedChains) {
    valid += (valid.empty() ? "" : ", ") + std::string(spec.name);
  }
  throw std::invalid_argument("unknown chain '" + std::string(name) + "' (valid: " + valid + ")");
}

Chain named_chain(const RobotModel& model, core::Side side, std::string_view kind) {
  return named_chain(model, std::string(core::to_string(side)) + "_" + std::string(kind));
}

}  // namespace bodyfollow::kinematics
