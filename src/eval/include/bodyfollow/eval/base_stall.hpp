#pragma once
// Whether a person sees the base follow a drive that the safety layer lets through. Something
// the safety layer does not watch can hold the base: in a traced Phase II trial the pushing
// hand, held past the region's front edge, went in between two shelf boards, and the base
// crept 0.1 m in 150 s under a drive let through at 0.01 m/s (the arm against the shelf, most
// likely; the contacts were not traced). A person sees
// the robot stand still on the display and treats the drive as refused. Judged over windows
// in which the let-through velocity would have moved the base `window` metres: a window in
// which it moved under `share` of that is a stall.
#include <cmath>

namespace bodyfollow::eval {

class BaseStall {
 public:
  BaseStall(double window, double share) : window_(window), share_(share) {}

  // The drive begins (or begins again) with the base at (x, y) at time t.
  void begin(double x, double y, double t) {
    from_x_ = x;
    from_y_ = y;
    last_t_ = t;
    expected_ = 0.0;
    stalled_ = false;
  }
  // The base at (x, y) at t, while the safety layer lets `let_speed` (m/s) through.
  void observe(double x, double y, double t, double let_speed) {
    expected_ += std::abs(let_speed) * (t - last_t_);
    last_t_ = t;
    if (expected_ < window_) return;
    stalled_ = std::hypot(x - from_x_, y - from_y_) < share_ * expected_;
    from_x_ = x;
    from_y_ = y;
    expected_ = 0.0;
  }
  // One tick, driving or not: a drive's first tick begins the watch, its later ticks are
  // observed, and with no drive there is nothing to judge (not stalled).
  void watch(bool driving, double x, double y, double t, double let_speed) {
    if (!driving) {
      watching_ = false;
      stalled_ = false;
    } else if (watching_) {
      observe(x, y, t, let_speed);
    } else {
      begin(x, y, t);
      watching_ = true;
    }
  }
  // Whether the last whole window was a stall.
  [[nodiscard]] bool stalled() const { return stalled_; }

 private:
  double window_;
  double share_;
  double from_x_ = 0.0;
  double from_y_ = 0.0;
  double last_t_ = 0.0;
  double expected_ = 0.0;
  bool stalled_ = false;
  bool watching_ = false;  // watch(): a drive was being watched last tick
};

}  // namespace bodyfollow::eval
