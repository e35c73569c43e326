#pragma once
// Shared argument check of the tests' confidence levels (private to the module).
#include <stdexcept>
#include <string>

namespace bodyfollow::stats::detail {

inline void check_confidence(double confidence, const char* what) {
  if (!(confidence > 0.0 && confidence < 1.0))
    throw std::invalid_argument(std::string(what) + ": confidence " + std::to_string(confidence) +
                                " is outside (0, 1)");
}

}  // namespace bodyfollow::stats::detail
