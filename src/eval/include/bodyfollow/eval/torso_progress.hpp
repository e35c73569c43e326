#pragma once
// Whether a person sees the torso move the way they are moving it. They judge by the display,
// in steps of `seen` (smaller changes go unnoticed), and a push or a gaze tilt under which the
// torso has not been seen to move for a while is given up or changed. One tracker serves the
// coupled raise (a hand held above the region's top, eq. 4) and the coupled lowering (a gaze
// below the eq. 2 threshold).
#include <algorithm>

namespace bodyfollow::eval {

class TorsoProgress {
 public:
  // The motion begins at `torso` (m) at time t (s), rising (direction > 0) or sinking.
  void begin(double torso, double t, double direction) {
    from_ = farthest_ = torso;
    moved_at_ = t;
    rising_ = direction > 0.0;
  }
  // The torso as seen at t: a new farthest point if it is at least `seen` beyond the last.
  void observe(double torso, double t, double seen) {
    if (rising_ ? torso > farthest_ + seen : torso < farthest_ - seen) {
      farthest_ = torso;
      moved_at_ = t;
    }
  }
  // Whether it has been seen to move at all since the motion began.
  [[nodiscard]] bool moved() const { return rising_ ? farthest_ > from_ : farthest_ < from_; }
  // The person is not judging yet (their own hand is still on its way): the time the torso has
  // been still counts from t.
  void not_judged_before(double t) { moved_at_ = std::max(moved_at_, t); }
  // s since it was last seen to move (or since the motion began).
  [[nodiscard]] double still_for(double t) const { return t - moved_at_; }

 private:
  double from_ = 0.0;
  double farthest_ = 0.0;
  double moved_at_ = 0.0;
  bool rising_ = true;
};

}  // namespace bodyfollow::eval
