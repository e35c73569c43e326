#include "bodyfollow/eval/human_min_jerk.hpp"

#include <algorithm>
#include <cmath>

#include "bodyfollow/core/eigen_conversions.hpp"

namespace bodyfollow::eval {

namespace {
double clamp01(double tau) {
  return std::clamp(tau, 0.0, 1.0);
}

// tau of t within [start, start + duration]; a zero duration is a step at start.
double tau_of(double t, double start_time, double duration) {
  if (duration <= 0.0) return t >= start_time ? 1.0 : 0.0;
  if (t >= start_time + duration) return 1.0;  // exactly at end_time(), despite rounding
  return clamp01((t - start_time) / duration);
}
// Inside the movement (derivatives are zero outside it and for a jump).
bool moving(double t, double start_time, double duration) {
  return duration > 0.0 && t > start_time && t < start_time + duration;
}
}  // namespace

double min_jerk_s(double tau) {
  const double u = clamp01(tau);
  return u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
}
double min_jerk_tau(double s) {
  // min_jerk_s rises monotonically from 0 to 1: bisection, 30 halvings.
  const double share = clamp01(s);
  double lo = 0.0, hi = 1.0;
  for (int k = 0; k < 30; ++k) {
    const double mid = 0.5 * (lo + hi);
    (min_jerk_s(mid) < share ? lo : hi) = mid;
  }
  return hi;
}
double min_jerk_ds(double tau) {
  const double u = clamp01(tau);
  return 30.0 * u * u * (1.0 - u) * (1.0 - u);
}
double min_jerk_dds(double tau) {
  const double u = clamp01(tau);
  return 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u);
}

double norm(const core::Vec3& a) {
  return std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
}

core::Vec3 MinJerkVec3::position(double t) const {
  const double tau = tau_of(t, start_time, duration);
  if (tau >= 1.0) return end;  // exactly at rest on the end, not start + (end - start)
  return add(start, scale(sub(end, start), min_jerk_s(tau)));
}
core::Vec3 MinJerkVec3::velocity(double t) const {
  if (!moving(t, start_time, duration)) return {};
  return scale(sub(end, start), min_jerk_ds(tau_of(t, start_time, duration)) / duration);
}
core::Vec3 MinJerkVec3::acceleration(double t) const {
  if (!moving(t, start_time, duration)) return {};
  return scale(sub(end, start),
               min_jerk_dds(tau_of(t, start_time, duration)) / (duration * duration));
}

double angle_between(const core::Quat& a, const core::Quat& b) {
  const double dot = std::fabs(a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z);
  return 2.0 * std::acos(std::min(1.0, dot));
}

core::Quat MinJerkQuat::orientation(double t) const {
  const double s = min_jerk_s(tau_of(t, start_time, duration));
  // Eigen's slerp takes the shorter arc; fixed size, no allocation.
  return core::to_quat(
      core::to_eigen(start).normalized().slerp(s, core::to_eigen(end).normalized()));
}
double MinJerkQuat::angular_speed(double t) const {
  if (!moving(t, start_time, duration)) return 0.0;
  return angle_between(start, end) * min_jerk_ds(tau_of(t, start_time, duration)) / duration;
}

}  // namespace bodyfollow::eval
