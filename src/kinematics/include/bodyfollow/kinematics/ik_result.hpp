#pragma once
// What an IK solve is given to spend (IkBudget) and what it returns (IkResult).
#include <array>
#include <cstdint>
#include <limits>
#include <string_view>

#include "bodyfollow/kinematics/types.hpp"

namespace bodyfollow::kinematics {

enum class IkStatus : std::uint8_t {
  solved = 0,            // q reaches the target within tolerance
  not_found = 1,         // one-shot: budget spent without a solution; q = the closest found
  step_limited = 2,      // tracking: q moved toward the nearest solution (or, out of reach,
                         // the closest configuration) as far as one step allows, all joints
                         // slowed alike
  unreachable = 3,       // tracking: q is the closest configuration reachable without a jump
                         // (a local minimum of the pose error inside the limits and margins)
  budget_exhausted = 4,  // tracking: budget spent while still converging; q is the best so far
  jump_rejected = 5,     // tracking: the change exceeded max_joint_jump; q = current joints
  invalid_input = 6,     // non-finite target, wrong-sized or non-finite joints, dt <= 0 or a
                         // current joint more than one step past its limit; q = input (hold)
};
inline constexpr std::array<std::string_view, 7> kIkStatusNames{
    "solved",           "not_found",     "step_limited", "unreachable",
    "budget_exhausted", "jump_rejected", "invalid_input"};

[[nodiscard]] constexpr std::string_view to_string(IkStatus status) {
  return kIkStatusNames[static_cast<std::size_t>(status)];
}

// A monotonic clock in seconds, supplied by the caller: real-time code reads no clock itself,
// and tests run on iteration budgets alone, which makes every result reproducible.
struct IkClock {
  double (*now)(void* context) = nullptr;
  void* context = nullptr;
  [[nodiscard]] bool valid() const { return now != nullptr; }
  [[nodiscard]] double read() const { return now(context); }
};

// What one solve may spend. An iteration is one forward kinematics + Jacobian evaluation
// (a damped least squares step or an SLSQP function evaluation). The wall-clock limit is
// checked only when a clock is given; it bounds the worst case but makes results depend on
// the machine, so the iteration limit is the reproducible one.
struct IkBudget {
  int max_iterations = 1000000;
  double timeout = std::numeric_limits<double>::infinity();  // s, used with clock
  IkClock clock;
};

struct IkResult {
  IkStatus status = IkStatus::invalid_input;
  JointVector q;                                                       // within limits
  double position_error = std::numeric_limits<double>::infinity();     // m
  double orientation_error = std::numeric_limits<double>::infinity();  // rad
  int iterations = 0;  // forward kinematics + Jacobian evaluations spent
  int attempts = 0;    // starts: the seed, then random restarts (tracking: 1)
  [[nodiscard]] bool solved() const { return status == IkStatus::solved; }
};

}  // namespace bodyfollow::kinematics
