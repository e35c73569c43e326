#pragma once
// A reach as Meyer et al.'s stochastic optimized-submovement model describes it (Meyer,
// Abrams, Kornblum, Wright and Smith 1988, Psychol. Rev. 95(3):340-370): a primary
// sub-movement aimed at the target lands with noise whose SD grows with the distance moved
// (and a small mean undershoot, Elliott et al. 2001); if the hand is then outside the target
// tolerance, after a visual-feedback pause the person makes a corrective sub-movement from
// where the hand is, with the same rule, until the hand is within tolerance or the
// correction budget (profile.max_corrections) is spent. Each sub-movement is a min-jerk
// movement whose duration is Fitts' time for its own distance and the width it is planned
// for: its effective width 4.133 SD when that is coarser than the target width 2 r, else 2 r
// (docs/participants.md, "Reaches").
//
// A plan is a fixed-capacity value (no allocation); position(t) is the hand's intended
// position at time t (the caller adds tremor and tracking noise).
#include <array>
#include <cstddef>

#include "bodyfollow/eval/human_min_jerk.hpp"
#include "bodyfollow/eval/human_random.hpp"
#include "bodyfollow/eval/participant_profile.hpp"

namespace bodyfollow::eval {

inline constexpr std::size_t kMaxSubmovements = 9;  // primary + up to 8 corrections

// A straight corridor the hand keeps to on its way: the gap between the open fingers around
// an object on the final approach to a grasp. Across it (`across`, unit) the person steers
// within `width`: each sub-movement's endpoint spread across the corridor is at most what
// fills it (an effective width 4.133 SD = width), and a sub-movement that would spread wider
// is planned for the corridor's width instead (a slower Fitts movement). Along it and in the
// third direction the spread is the usual one. width 0: no corridor.
struct Corridor {
  core::Vec3 across{};
  double width = 0.0;  // m
};

struct ReachPlan {
  std::array<MinJerkVec3, kMaxSubmovements> submovements{};
  std::size_t count = 0;          // sub-movements used (>= 1)
  core::Vec3 target;              // where the person aimed
  double tolerance_m = 0.0;       // radius they accept
  bool within_tolerance = false;  // the last sub-movement ended inside the tolerance

  [[nodiscard]] double start_time() const { return submovements[0].start_time; }
  // s: when the last sub-movement ends (the hand is then at rest at final_position()).
  [[nodiscard]] double end_time() const { return submovements[count - 1].end_time(); }
  [[nodiscard]] core::Vec3 final_position() const { return submovements[count - 1].end; }
  // The hand's intended position at t: the active sub-movement, or at rest between them.
  [[nodiscard]] core::Vec3 position(double t) const;
  [[nodiscard]] core::Vec3 velocity(double t) const;
  // Index of the sub-movement active (or last finished) at t.
  [[nodiscard]] std::size_t submovement_at(double t) const;
};

// Plans the reach from `start` (hand at rest at start_time) to within tolerance_m of target.
// tolerance_m must be > 0. Draws the endpoint noise from rng.
[[nodiscard]] ReachPlan plan_reach(const ParticipantProfile& profile, const core::Vec3& start,
                                   const core::Vec3& target, double tolerance_m, double start_time,
                                   HumanRandom& rng, const Corridor& corridor = {});

// A reach of the whole controller pose: the position follows plan_reach; the orientation turns
// from start to target with the min-jerk law over the primary sub-movement and is then held
// (an assumption: corrections are translations; docs/participants.md).
struct PoseReachPlan {
  ReachPlan position;
  MinJerkQuat orientation;

  [[nodiscard]] double end_time() const { return position.end_time(); }
  [[nodiscard]] core::Pose pose(double t) const {
    return {position.position(t), orientation.orientation(t)};
  }
};

[[nodiscard]] PoseReachPlan plan_pose_reach(const ParticipantProfile& profile,
                                            const core::Pose& start, const core::Pose& target,
                                            double tolerance_m, double start_time, HumanRandom& rng,
                                            const Corridor& corridor = {});

}  // namespace bodyfollow::eval
