#include "input_check.hpp"

#include <cmath>
#include <span>

namespace bodyfollow::core {
namespace {

// Walks the fields in order and keeps the first problem.
class Checker {
 public:
  explicit Checker(const InputCheckConfig& config) : config_(config) {}

  [[nodiscard]] bool failed() const { return verdict_.status != StepStatus::ok; }
  [[nodiscard]] const InputVerdict& verdict() const { return verdict_; }

  void fail(StepStatus status, InputField field, double value) {
    if (!failed()) verdict_ = {status, {field, value}};
  }

  void scalar(InputField field, double x) {
    if (failed()) return;
    if (!std::isfinite(x)) {
      fail(StepStatus::rejected_non_finite, field, x);
    } else if (std::abs(x) > config_.max_magnitude) {
      fail(StepStatus::rejected_out_of_range, field, x);
    }
  }
  void scalars(InputField field, std::span<const double> xs) {
    for (const double x : xs) scalar(field, x);
  }
  void vec(InputField field, const Vec3& v) {
    scalar(field, v.x);
    scalar(field, v.y);
    scalar(field, v.z);
  }
  void quat(InputField field, const Quat& q) {
    for (const double c : {q.w, q.x, q.y, q.z}) {
      if (!failed() && !std::isfinite(c)) fail(StepStatus::rejected_non_finite, field, c);
    }
    if (failed()) return;
    const double norm = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    if (std::abs(norm - 1.0) > config_.quaternion_tolerance) {
      fail(StepStatus::rejected_non_unit_quaternion, field, norm);
    }
  }
  void pose(InputField field, const Pose& X) {
    vec(field, X.p);
    quat(field, X.q);
  }

 private:
  const InputCheckConfig& config_;
  InputVerdict verdict_;
};

constexpr InputField kHandPose[] = {InputField::hand_pose_left, InputField::hand_pose_right};
constexpr InputField kTouchpad[] = {InputField::touchpad_left, InputField::touchpad_right};
constexpr InputField kArmJoints[] = {InputField::arm_joints_left, InputField::arm_joints_right};
constexpr InputField kFingers[] = {InputField::fingers_left, InputField::fingers_right};
constexpr InputField kEndEffector[] = {InputField::end_effector_left,
                                       InputField::end_effector_right};

}  // namespace

InputVerdict check_inputs(const InputCheckConfig& config, const OperatorInput& input,
                          const RobotState& robot, double t, bool has_previous,
                          double t_previous) noexcept {
  Checker c(config);
  if (!std::isfinite(t)) {
    c.fail(StepStatus::rejected_non_finite, InputField::time, t);
  } else if (has_previous && t < t_previous) {
    c.fail(StepStatus::rejected_time_went_back, InputField::time, t);
  }
  if (input.headset.tracked) c.quat(InputField::headset_orientation, input.headset.R_O_H);
  for (const Side side : kSides) {
    const HandController& hand = input.hands[index(side)];
    if (hand.tracked) c.pose(kHandPose[index(side)], hand.X_O_C);
  }
  for (const Side side : kSides) {
    const Touchpad& pad = input.hands[index(side)].touchpad;
    c.scalar(kTouchpad[index(side)], pad.x);
    c.scalar(kTouchpad[index(side)], pad.y);
  }
  c.scalar(InputField::torso, robot.torso);
  c.scalar(InputField::head_joints, robot.head_pan);
  c.scalar(InputField::head_joints, robot.head_tilt);
  for (const Side side : kSides) c.scalars(kArmJoints[index(side)], robot.arms[index(side)].q);
  for (const Side side : kSides) {
    c.scalars(kFingers[index(side)], robot.arms[index(side)].fingers);
  }
  for (const Side side : kSides) c.pose(kEndEffector[index(side)], robot.arms[index(side)].X_B_EE);
  const BaseOdometry& o = robot.odometry;
  for (const double x : {o.x, o.y, o.yaw, o.vx, o.vy, o.wz}) c.scalar(InputField::odometry, x);
  return c.verdict();
}

}  // namespace bodyfollow::core
