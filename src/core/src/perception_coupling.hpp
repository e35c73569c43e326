#pragma once
// Perception-centred coupling: head tilt -> torso (eq. 2), head pan -> base rotation (eq. 3).
#include "bodyfollow/core/coupling_config.hpp"
#include "bodyfollow/core/explanation.hpp"
#include "bodyfollow/core/head_config.hpp"
#include "bodyfollow/core/threshold.hpp"

namespace bodyfollow::core {

// Eq. 2 thresholds: lambda of the tilt range's bound in each direction, measured from
// tilt_center (0: eq. 2 as written).
struct TiltThresholds {
  double lower = 0.0;
  double upper = 0.0;
};
[[nodiscard]] TiltThresholds tilt_thresholds(const PerceptionCouplingConfig& coupling,
                                             const HeadConfig& head) noexcept;

// Eq. 2: T_z^h = Gamma(theta_t; lambda theta_t^max, v_T), theta_t the mapped head tilt.
[[nodiscard]] Term head_tilt_term(const PerceptionCouplingConfig& coupling, const HeadConfig& head,
                                  double tilt, double torso_speed, ThresholdLatch& latch) noexcept;

// Eq. 3: psi_b-dot = Gamma(theta_p; lambda theta_p^max, alpha_M omega_b), theta_p the mapped
// head pan and alpha_M omega_b the rotation speed of the current base mode.
[[nodiscard]] Term head_pan_term(const PerceptionCouplingConfig& coupling, const HeadConfig& head,
                                 double pan, double rotation_speed, ThresholdLatch& latch) noexcept;

}  // namespace bodyfollow::core
