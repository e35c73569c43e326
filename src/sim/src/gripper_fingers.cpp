#include "bodyfollow/sim/gripper_fingers.hpp"

#include <stdexcept>
#include <string>

namespace bodyfollow::sim {

std::vector<std::int8_t> finger_of_geoms(const mjModel& m, const char* who) {
  std::vector<std::int8_t> finger(static_cast<std::size_t>(m.ngeom), -1);
  for (std::size_t f = 0; f < kFingerBodies.size(); ++f) {
    const int body = mj_name2id(&m, mjOBJ_BODY, kFingerBodies[f]);
    if (body < 0) {
      throw std::invalid_argument(std::string(who) + ": the model has no body '" +
                                  kFingerBodies[f] + "' (gripper finger)");
    }
    for (int g = 0; g < m.ngeom; ++g) {
      if (m.geom_bodyid[g] == body)
        finger[static_cast<std::size_t>(g)] = static_cast<std::int8_t>(f);
    }
  }
  return finger;
}

}  // namespace bodyfollow::sim
