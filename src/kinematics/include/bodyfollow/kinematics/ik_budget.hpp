#pragma once
// Counts what a solve spends against its IkBudget. The clock, when given, is read every
// kClockStride iterations: an iteration costs a fraction of a microsecond, so the overrun of a
// timeout stays far below the timeout itself while the clock costs little.
#include "bodyfollow/kinematics/ik_result.hpp"

namespace bodyfollow::kinematics {

class IkBudgetTracker {
 public:
  static constexpr int kClockStride = 4;

  explicit IkBudgetTracker(const IkBudget& budget)
      : budget_(budget), start_(budget.clock.valid() ? budget.clock.read() : 0.0) {}

  // Takes one iteration; false (and nothing taken) once the budget is spent.
  [[nodiscard]] bool take() {
    if (exhausted_) return false;
    if (used_ >= budget_.max_iterations) return exhaust();
    if (budget_.clock.valid() && used_ % kClockStride == 0 &&
        budget_.clock.read() - start_ >= budget_.timeout) {
      return exhaust();
    }
    ++used_;
    return true;
  }
  [[nodiscard]] bool exhausted() const { return exhausted_; }
  [[nodiscard]] int used() const { return used_; }

 private:
  bool exhaust() {
    exhausted_ = true;
    return false;
  }
  IkBudget budget_;
  double start_;
  int used_ = 0;
  bool exhausted_ = false;
};

}  // namespace bodyfollow::kinematics
