#pragma once
// Manipulation-centred coupling for one active arm: end-effector height -> torso (eq. 4),
// end-effector x/y -> base translation candidates (eq. 5). Positions in base_footprint.
#include <array>

#include "bodyfollow/core/coupling_config.hpp"
#include "bodyfollow/core/explanation.hpp"
#include "bodyfollow/core/threshold.hpp"

namespace bodyfollow::core {

// Eq. 4: +v_T above z_max, -v_T below z_min, 0 otherwise.
[[nodiscard]] Term arm_height_term(const ManipulationCouplingConfig& region, Side arm, double z,
                                   double torso_speed, ThresholdLatch& latch) noexcept;

// Eq. 5, every boundary at once (indexed by ReachIndex): forward above x_max, backward below
// x_min, left above y_max, right below y_min. Eq. 5's case order would pick one per arm;
// the paper's priority ("if multiple boundaries are activated") is applied to all of them
// together in choose_translation (eq. 7), so each is reported here.
[[nodiscard]] std::array<Term, kReachBoundaries> arm_reach_terms(
    const ManipulationCouplingConfig& region, Side arm, double x, double y, double speed,
    ThresholdLatch& x_latch, ThresholdLatch& y_latch) noexcept;

}  // namespace bodyfollow::core
