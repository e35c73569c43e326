#pragma once
// Arm rules: elbow proximity (stage 1), end-effector contacts and the base/torso motions they
// block (stage 1), and the end-effector target filter (stage 2).
#include "bodyfollow/core/commands.hpp"
#include "bodyfollow/core/perception.hpp"
#include "bodyfollow/core/safety_config.hpp"
#include "bodyfollow/core/safety_report.hpp"
#include "bodyfollow/core/safety_world.hpp"

namespace bodyfollow::core {

// The elbow's clearance to furniture (3-D) and, with use_laser, to laser points (horizontal:
// a laser return stands for a wall). The alert rises below alert_distance and clears above
// alert_distance + hysteresis; returns the new alert state.
[[nodiscard]] bool elbow_alert(const ElbowSafetyConfig& config, const SafetyWorld& world, Side side,
                               bool was_alert, ElbowReport& why) noexcept;

// Blocks from one measured end effector: below a top and horizontally within
// base_block_distance of the box -> base translation toward it; above a top and within
// torso_block_distance -> torso down. Adds to `blocks`; reports the nearest box.
void end_effector_blocks(const EndEffectorSafetyConfig& config, const SafetyWorld& world, Side side,
                         MotionBlocks& blocks, bool& torso_down, EndEffectorReport& why) noexcept;

// The active arm's target, with its displacement from the measured end effector stripped of
// every component toward a box that the end effector or a hand point (ArmWorld::p_B_hand) is
// closer to than the clearance (top_clearance above a top, side_clearance otherwise), except,
// above a top, what still keeps that point touch_clearance above it; other directions stay
// free. With `last_target_B` (the arm's target of the previous tick, when it
// was active then) the target also goes no further toward such a box than that one did.
// Unchanged, bit for bit, when no component is removed.
[[nodiscard]] Pose filter_end_effector(const EndEffectorSafetyConfig& config,
                                       const SafetyWorld& world, Side side, const Pose& target,
                                       const Vec3* last_target_B, EndEffectorReport& why) noexcept;

}  // namespace bodyfollow::core
