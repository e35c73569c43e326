#pragma once
// Base rules: speed mode by workspace area (stage 1) and the twist filter (stage 2).
#include "bodyfollow/core/commands.hpp"
#include "bodyfollow/core/perception.hpp"
#include "bodyfollow/core/safety_config.hpp"
#include "bodyfollow/core/safety_report.hpp"
#include "bodyfollow/core/safety_scratch.hpp"
#include "bodyfollow/core/safety_world.hpp"

#include <span>

namespace bodyfollow::core {

// Fast while the base centre is inside the fast region (by `hysteresis` to turn fast again).
[[nodiscard]] BaseSpeedMode speed_mode(const SpeedModeConfig& config, const SafetyWorld& world,
                                       BaseSpeedMode previous, SpeedModeReport& why) noexcept;

// Zeroes blocked directions, caps the speeds, then reduces each velocity component toward a
// laser point (only the nearest points of each obstacle surface, see surface_radius): at clearance
// d its allowed share is s(d) = clamp((d - stop) / (slow - stop), 0, 1) of the requested one, for
// translation (along the point's direction) and for rotation (the sweep of the nearest footprint
// point). Constraints are met jointly by repeated projection; if that does not converge, or more
// than scratch.size() points are near, the translation is zeroed (and with too many points the
// rotation too).
[[nodiscard]] BaseTwist filter_base(const BaseSafetyConfig& config, const SafetyWorld& world,
                                    const MotionBlocks& blocks, const BaseTwist& requested,
                                    std::span<LaserCandidate> scratch,
                                    BaseSafetyReport& why) noexcept;

// The damping share s(d) above.
[[nodiscard]] double damping_share(const BaseSafetyConfig& config, double clearance) noexcept;

}  // namespace bodyfollow::core
