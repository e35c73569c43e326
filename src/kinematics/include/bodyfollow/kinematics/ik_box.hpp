#pragma once
// The joint box an IK search stays inside: the joint limits for a one-shot solve; for a
// tracking step, the limits less a margin intersected with what one step may move.
#include <algorithm>

#include "bodyfollow/kinematics/types.hpp"

namespace bodyfollow::kinematics {

struct IkBox {
  JointVector lower;
  JointVector upper;

  [[nodiscard]] int dof() const { return static_cast<int>(lower.size()); }
  [[nodiscard]] bool contains(const JointVector& q) const {
    for (int i = 0; i < dof(); ++i) {
      if (!(q[i] >= lower[i] && q[i] <= upper[i])) return false;
    }
    return true;
  }
  // Moves q onto the box (per joint), leaving coordinates inside unchanged.
  void project(JointVector& q) const {
    for (int i = 0; i < dof(); ++i) q[i] = std::min(std::max(q[i], lower[i]), upper[i]);
  }
};

}  // namespace bodyfollow::kinematics
