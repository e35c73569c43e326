#include "bodyfollow/eval/participant_hand.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bodyfollow/core/eigen_conversions.hpp"

namespace bodyfollow::eval {
namespace {
constexpr double kReachTolerance = 0.008;  // m the person aims to be within
constexpr double kFollowTime = 0.3;        // s the arm takes to catch up with a reach's end
const core::Vec3 kRest{0.3, 0.0, 1.0};     // where the hand rests in O (the clutch point)
}  // namespace

ParticipantHand::ParticipantHand(const ParticipantProfile& profile, HumanRandom& rng)
    : profile_(profile), rng_(rng) {}

core::Pose ParticipantHand::controller_for(const core::Pose& goal_B,
                                           const core::RobotState& robot) const {
  const Eigen::Vector3d dp = core::to_eigen(goal_B.p) - core::to_eigen(latch_EE_.p) -
                             Eigen::Vector3d(0.0, 0.0, robot.torso - latch_torso_);
  const Eigen::Quaterniond q = core::to_eigen(goal_B.q) * core::to_eigen(latch_EE_.q).conjugate() *
                               core::to_eigen(latch_C_.q);
  return {core::to_vec3(core::to_eigen(latch_C_.p) + dp), core::to_quat(q.normalized())};
}

void ParticipantHand::reach(const core::Pose& goal_B, double t, const core::RobotState& robot,
                            double pace, const Corridor& corridor) {
  const core::Pose goal = controller_for(goal_B, robot);
  // Past the person's comfortable travel from the clutch point: bring the hand back and grip
  // again first (unless it is already back there: then they stretch).
  const double from_rest = (core::to_eigen(pose_.p) - core::to_eigen(kRest)).norm();
  if (active_ && !reclutch_ && from_rest > 0.05 && needs_reclutch(profile_, latch_C_.p, goal.p)) {
    reclutch_ = plan_reclutch(profile_, pose_.p, kRest, t, rng_);
    reclutch_grip_was_ = false;
    pending_ = PendingReach{goal_B, pace, corridor};
    reach_.reset();
    return;
  }
  plan(goal, t, pace, corridor);
}

void ParticipantHand::plan(const core::Pose& goal_C, double t, double pace,
                           const Corridor& corridor) {
  reach_ = plan_pose_reach(profile_, pose_, goal_C, kReachTolerance, t, rng_, corridor);
  const double distance = (core::to_eigen(goal_C.p) - core::to_eigen(pose_.p)).norm();
  const double duration = reach_->end_time() - t;
  reach_stretch_ = duration > 1e-6 ? std::max(1.0, distance / pace / duration) : 1.0;
}

bool ParticipantHand::reached(double t) const {
  return !reach_ || t >= reach_->position.start_time() +
                             reach_stretch_ * (reach_->end_time() - reach_->position.start_time());
}

bool ParticipantHand::settled(double t) const {
  if (reclutch_ || pending_ || pressing(t)) return false;
  return reached(t - kFollowTime);
}

void ParticipantHand::press(Button button, double t) {
  button_ = button;
  press_start_ = t;
  press_end_ = t + profile_.press_hold_s;
}
void ParticipantHand::press_grip(double t) {
  press(Button::grip, t);
}
void ParticipantHand::press_trigger(double t) {
  press(Button::trigger, t);
}
void ParticipantHand::press_menu(double t) {
  press(Button::menu, t);
  active_ = false;  // the arm goes home, then pauses
}

void ParticipantHand::write(double t, const core::RobotState& robot, const core::Vec3& noise,
                            core::HandController& out) {
  bool grip = false;
  if (reclutch_) {
    const ReclutchPlan::Sample sample = reclutch_->at(t);
    pose_.p = sample.hand;
    grip = sample.grip_button;
    if (sample.done && !grip) {
      reclutch_.reset();
      if (pending_) {
        const PendingReach goal = *pending_;
        pending_.reset();
        plan(controller_for(goal.goal_B, robot), t, goal.pace, goal.corridor);
      }
    }
  } else if (reach_) {
    const double t0 = reach_->position.start_time();
    pose_ = reach_->pose(t0 + (t - t0) / reach_stretch_);
  }
  const bool pressed = t >= press_start_ && t < press_end_;
  grip = grip || (pressed && button_ == Button::grip);
  out.tracked = true;
  out.X_O_C = {core::to_vec3(core::to_eigen(pose_.p) + core::to_eigen(noise)), pose_.q};
  out.grip = grip;
  out.trigger = pressed && button_ == Button::trigger;
  out.menu = pressed && button_ == Button::menu;
  if (grip && !grip_was_) {
    // The controller toggles the arm and, when it becomes active, latches this tick's
    // controller pose and the measured end effector.
    active_ = !active_;
    if (active_) {
      latch_C_ = out.X_O_C;
      latch_EE_ = robot.arms[core::index(side_)].X_B_EE;
      latch_torso_ = robot.torso;
    }
  }
  grip_was_ = grip;
}

}  // namespace bodyfollow::eval
