#pragma once
// Combining the coupling terms: the saturated torso sum (eq. 6) and the one-direction base
// translation choice (eq. 7).
#include "bodyfollow/core/explanation.hpp"

namespace bodyfollow::core {

// Eq. 6: T_z-dot = sat_[-v_T, v_T](T_z^h + sum over active arms of T_z^{a,i}). Rule: the
// single nonzero term's rule, eq6_torso_sum when several are nonzero, none when none is.
struct TorsoSum {
  double value = 0.0;
  Rule rule = Rule::none;
  Term cause;  // the first nonzero term (head, then left arm, then right arm)
  bool saturated = false;
};
[[nodiscard]] TorsoSum saturated_torso_sum(const TorsoTerms& terms, double torso_speed) noexcept;

// Eq. 7: one nonzero candidate by the priority backward > sideways > forward, over the
// candidates of the channels coupling drives this tick. Opposing sideways candidates (one
// arm out to the left, the other to the right) with nothing backward hold the base
// (eq7_conflict): moving either way would overextend the other arm, and falling through to
// forward would break the priority. Rule: eq5_arm_reach for a single candidate,
// eq7_priority when several entered the choice.
struct TranslationChoice {
  double vx = 0.0;
  double vy = 0.0;
  Rule rule = Rule::none;
  Term cause;  // the chosen candidate (conflict: the left-moving one)
  std::uint8_t candidates = 0;
};
[[nodiscard]] TranslationChoice choose_translation(const ReachCandidates& reach,
                                                   bool forward_backward_coupled,
                                                   bool sideways_coupled) noexcept;

}  // namespace bodyfollow::core
