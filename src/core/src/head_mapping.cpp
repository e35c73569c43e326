#include "head_mapping.hpp"

#include <algorithm>
#include <cmath>

#include "bodyfollow/core/eigen_conversions.hpp"

namespace bodyfollow::core {

HeadCommand clamp_head(const HeadConfig& config, double pan, double tilt) noexcept {
  return {std::clamp(pan, config.pan_min, config.pan_max),
          std::clamp(tilt, config.tilt_min, config.tilt_max)};
}

HeadCommand map_head(const HeadConfig& config, const Headset& headset, double dt,
                     const HeadCommand& previous, HeadExplanation& why) noexcept {
  why.filtered = config.filter_time_constant > 0.0;
  if (!headset.tracked) {
    why.rule = Rule::tracking_lost;
    return previous;
  }
  // The headset's forward axis in O gives yaw (about +z, left positive) and elevation
  // (above the horizontal); roll does not reach the 2-DoF head.
  const Eigen::Vector3d forward = to_eigen(headset.R_O_H).normalized() * Eigen::Vector3d::UnitX();
  why.rule = Rule::headset;
  why.yaw = std::atan2(forward.y(), forward.x());
  why.elevation = std::atan2(forward.z(), std::hypot(forward.x(), forward.y()));
  why.pan_mapped = why.yaw;
  why.tilt_mapped = why.elevation - config.pitch_offset;

  HeadCommand head = clamp_head(config, why.pan_mapped, why.tilt_mapped);
  why.pan_clamped = head.pan != why.pan_mapped;
  why.tilt_clamped = head.tilt != why.tilt_mapped;
  if (why.filtered) {
    const double alpha = 1.0 - std::exp(-dt / config.filter_time_constant);
    head.pan = previous.pan + alpha * (head.pan - previous.pan);
    head.tilt = previous.tilt + alpha * (head.tilt - previous.tilt);
  }
  return head;
}

}  // namespace bodyfollow::core
