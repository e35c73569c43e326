#pragma once
// The recent targets of one tracking stream, and a short prediction of where the target goes
// next (IkSolver::track's look-ahead on the operator's motion).
//
// A teleoperation stream is smooth: the last target and this one give the target's velocity, and
// extrapolating it a few steps says where the arm will be asked to go. Only targets already
// given are used. The history belongs to one stream: a call whose current joints are not the
// joints the last step returned (or whose dt differs) starts a new one, so an unrelated call
// is never steered by an old stream. Allocation-free.
#include "bodyfollow/kinematics/types.hpp"

namespace bodyfollow::kinematics {

class IkTargetHistory {
 public:
  // Does a step from q_current with this dt continue the stream of the last recorded step?
  [[nodiscard]] bool continues(const JointVector& q_current, double dt) const {
    return recorded_ && dt == dt_ && q_current.size() == q_returned_.size() &&
           q_current == q_returned_;
  }
  void reset() { recorded_ = false; }
  // After a step toward X_RG that returned q.
  void record(const Pose& X_RG, const JointVector& q, double dt) {
    last_ = X_RG;
    q_returned_ = q;
    dt_ = dt;
    recorded_ = true;
  }
  // With the stream continued by a step toward X_RG: where the target is `steps` steps later
  // if it keeps the velocity of the last step (last recorded target -> X_RG). False without
  // a recorded target, or when the target did not move (nothing to anticipate).
  [[nodiscard]] bool predict(const Pose& X_RG, double steps, Pose& X_predicted) const {
    if (!recorded_) return false;
    const Eigen::Vector3d dp = X_RG.translation() - last_.translation();
    const Eigen::AngleAxisd turn(X_RG.linear() * last_.linear().transpose());
    if (dp.squaredNorm() == 0.0 && turn.angle() == 0.0) return false;
    X_predicted.linear() =
        Eigen::AngleAxisd(steps * turn.angle(), turn.axis()).toRotationMatrix() * X_RG.linear();
    X_predicted.translation() = X_RG.translation() + steps * dp;
    X_predicted.makeAffine();
    return true;
  }

 private:
  Pose last_ = Pose::Identity();
  JointVector q_returned_;
  double dt_ = 0.0;
  bool recorded_ = false;
};

}  // namespace bodyfollow::kinematics
