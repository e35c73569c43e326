#include "coupling_choice.hpp"

#include <algorithm>

namespace bodyfollow::core {
namespace {

constexpr std::size_t at(ReachIndex i) {
  return static_cast<std::size_t>(i);
}

// The first fired candidate of one boundary, left arm first; nullptr when none fired.
const Term* first_fired(const ReachCandidates& reach, ReachIndex boundary) {
  for (const Side side : kSides) {
    const Term& term = reach.arms[index(side)][at(boundary)];
    if (term.value != 0.0) return &term;
  }
  return nullptr;
}

}  // namespace

TorsoSum saturated_torso_sum(const TorsoTerms& terms, double torso_speed) noexcept {
  TorsoSum out;
  int nonzero = 0;
  double sum = 0.0;
  for (const Term* term : {&terms.head, &terms.arms[0], &terms.arms[1]}) {
    if (term->value == 0.0) continue;
    if (nonzero++ == 0) out.cause = *term;
    sum += term->value;
  }
  out.value = std::clamp(sum, -torso_speed, torso_speed);
  out.saturated = out.value != sum;
  out.rule = nonzero == 0 ? Rule::none : (nonzero == 1 ? out.cause.rule : Rule::eq6_torso_sum);
  return out;
}

TranslationChoice choose_translation(const ReachCandidates& reach, bool forward_backward_coupled,
                                     bool sideways_coupled) noexcept {
  TranslationChoice out;
  int candidates = 0;
  for (const Side side : kSides) {
    const auto& terms = reach.arms[index(side)];
    if (forward_backward_coupled) {
      candidates += terms[at(ReachIndex::x_max)].value != 0.0;
      candidates += terms[at(ReachIndex::x_min)].value != 0.0;
    }
    if (sideways_coupled) {
      candidates += terms[at(ReachIndex::y_max)].value != 0.0;
      candidates += terms[at(ReachIndex::y_min)].value != 0.0;
    }
  }
  out.candidates = static_cast<std::uint8_t>(candidates);
  if (candidates == 0) return out;

  const Term* backward = forward_backward_coupled ? first_fired(reach, ReachIndex::x_min) : nullptr;
  const Term* left = sideways_coupled ? first_fired(reach, ReachIndex::y_max) : nullptr;
  const Term* right = sideways_coupled ? first_fired(reach, ReachIndex::y_min) : nullptr;
  const Term* forward = forward_backward_coupled ? first_fired(reach, ReachIndex::x_max) : nullptr;
  const Rule chosen = candidates == 1 ? Rule::eq5_arm_reach : Rule::eq7_priority;
  if (backward != nullptr) {
    out.vx = backward->value;
    out.cause = *backward;
    out.rule = chosen;
  } else if (left != nullptr && right != nullptr) {
    out.cause = *left;
    out.rule = Rule::eq7_conflict;
  } else if (left != nullptr || right != nullptr) {
    out.cause = left != nullptr ? *left : *right;
    out.vy = out.cause.value;
    out.rule = chosen;
  } else {
    out.vx = forward->value;
    out.cause = *forward;
    out.rule = chosen;
  }
  return out;
}

}  // namespace bodyfollow::core
