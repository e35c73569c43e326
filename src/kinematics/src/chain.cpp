#include "bodyfollow/kinematics/chain.hpp"

#include <cmath>

namespace bodyfollow::kinematics {
namespace {

// R · Rot(axis, q): for the z axis only the first two columns mix, so skip the general
// Rodrigues product on the joints that dominate TIAGo's chains.
inline void rotate_about_axis(Eigen::Matrix3d& R, const Chain::Segment& s, double q) {
  const double c = std::cos(q);
  const double sn = std::sin(q);
  if (s.axis_is_z) {
    const Eigen::Vector3d x = R.col(0);
    const Eigen::Vector3d y = R.col(1);
    R.col(0) = c * x + sn * y;
    R.col(1) = c * y - sn * x;
    return;
  }
  const Eigen::Vector3d& a = s.axis;
  Eigen::Matrix3d K;
  K << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  const Eigen::Matrix3d rot = Eigen::Matrix3d::Identity() + sn * K + (1.0 - c) * (K * K);
  R = R * rot;
}

// Advances (R, p) across segment s at joint value q: fixed offset, then the joint's motion.
// Returns the joint's axis in the root frame (unchanged by its own rotation).
inline Eigen::Vector3d advance(Eigen::Matrix3d& R, Eigen::Vector3d& p, const Chain::Segment& s,
                               double q) {
  p.noalias() += R * s.p_prev;
  R = R * s.R_prev;
  const Eigen::Vector3d axis_R = R * s.axis;
  if (s.type == JointType::prismatic) {
    p.noalias() += axis_R * q;
  } else {
    rotate_about_axis(R, s, q);
  }
  return axis_R;
}

}  // namespace

void Chain::classify_axes() {
  for (Segment& s : segments_) s.axis_is_z = (s.axis - Eigen::Vector3d::UnitZ()).norm() < 1e-12;
}

void Chain::forward(const Eigen::Ref<const Eigen::VectorXd>& q, Pose& X_RT) const {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int i = 0; i < dof(); ++i) advance(R, p, segments_[static_cast<std::size_t>(i)], q[i]);
  p.noalias() += R * p_tip_;
  X_RT.linear() = R * R_tip_;
  X_RT.translation() = p;
}

void Chain::forward_and_jacobian(const Eigen::Ref<const Eigen::VectorXd>& q, Pose& X_RT,
                                 Jacobian& J) const {
  std::array<Eigen::Vector3d, kMaxChainDof> axes;
  std::array<Eigen::Vector3d, kMaxChainDof> origins;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  const int n = dof();
  for (int i = 0; i < n; ++i) {
    const Segment& s = segments_[static_cast<std::size_t>(i)];
    const std::size_t k = static_cast<std::size_t>(i);
    p.noalias() += R * s.p_prev;
    origins[k] = p;  // a prismatic joint's origin is not needed; harmless
    R = R * s.R_prev;
    axes[k] = R * s.axis;
    if (s.type == JointType::prismatic) {
      p.noalias() += axes[k] * q[i];
    } else {
      rotate_about_axis(R, s, q[i]);
    }
  }
  p.noalias() += R * p_tip_;
  X_RT.linear() = R * R_tip_;
  X_RT.translation() = p;

  J.resize(6, n);
  for (int i = 0; i < n; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    if (segments_[k].type == JointType::prismatic) {
      J.col(i) << axes[k], Eigen::Vector3d::Zero();
    } else {
      J.col(i) << axes[k].cross(p - origins[k]), axes[k];
    }
  }
}

void Chain::forward_all(const Eigen::Ref<const Eigen::VectorXd>& q,
                        std::array<Pose, kMaxChainDof + 1>& X_RJ) const {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  const int n = dof();
  for (int i = 0; i < n; ++i) {
    advance(R, p, segments_[static_cast<std::size_t>(i)], q[i]);
    X_RJ[static_cast<std::size_t>(i)].linear() = R;
    X_RJ[static_cast<std::size_t>(i)].translation() = p;
  }
  X_RJ[static_cast<std::size_t>(n)].translation() = p + R * p_tip_;
  X_RJ[static_cast<std::size_t>(n)].linear() = R * R_tip_;
}

JointVector Chain::mid_range() const {
  JointVector q(dof());
  for (int i = 0; i < dof(); ++i) {
    const JointLimits& l = limits_[static_cast<std::size_t>(i)];
    q[i] = std::isfinite(l.lower) && std::isfinite(l.upper) ? 0.5 * (l.lower + l.upper) : 0.0;
  }
  return q;
}

bool Chain::within_limits(const Eigen::Ref<const Eigen::VectorXd>& q, double tolerance) const {
  if (q.size() != dof()) return false;
  for (int i = 0; i < dof(); ++i) {
    const JointLimits& l = limits_[static_cast<std::size_t>(i)];
    if (!(q[i] >= l.lower - tolerance && q[i] <= l.upper + tolerance)) return false;
  }
  return true;
}

}  // namespace bodyfollow::kinematics
