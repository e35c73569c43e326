#include "bodyfollow/eval/human_reach.hpp"

#include <algorithm>

#include "bodyfollow/eval/human_fitts.hpp"

namespace bodyfollow::eval {

namespace {
constexpr double kEffectiveWidthPerSd = 4.133;  // the central 96 % of a normal

// Where one aimed sub-movement from `from` towards `target` lands: short by the undershoot,
// plus isotropic noise with SD proportional to the distance, its part across a corridor no
// wider than the corridor allows.
core::Vec3 noisy_endpoint(const ParticipantProfile& profile, const core::Vec3& from,
                          const core::Vec3& target, const Corridor& corridor, HumanRandom& rng) {
  const core::Vec3 delta = sub(target, from);
  const double distance = norm(delta);
  const double sd = profile.primary_endpoint_sd_rel * distance;
  const core::Vec3 aimed = add(from, scale(delta, 1.0 - profile.primary_undershoot_rel));
  core::Vec3 noise{sd * rng.standard_normal(), sd * rng.standard_normal(),
                   sd * rng.standard_normal()};
  if (corridor.width > 0.0 && sd > 0.0) {
    const double keep = std::min(1.0, corridor.width / kEffectiveWidthPerSd / sd);
    const double across = dot(noise, corridor.across);
    noise = add(noise, scale(corridor.across, (keep - 1.0) * across));
  }
  return add(aimed, noise);
}

// The width a sub-movement's duration is planned for: the accuracy it actually delivers, its
// effective width W_e = 4.133 SD (MacKenzie 1992; ISO 9241-9), when that is coarser than the
// target; else the target's width. A long primary movement is thus a fast, coarse Fitts
// movement and the corrections pay for the precision, so the whole reach stays close to
// Fitts' time for the whole movement (measured: HumanReach.PopulationReachTimesAgainstFitts).
double planned_width(const ParticipantProfile& profile, double distance, double target_width,
                     const Corridor& corridor) {
  const double coarse =
      std::max(target_width, kEffectiveWidthPerSd * profile.primary_endpoint_sd_rel * distance);
  return corridor.width > 0.0 ? std::min(coarse, std::max(target_width, corridor.width)) : coarse;
}
}  // namespace

ReachPlan plan_reach(const ParticipantProfile& profile, const core::Vec3& start,
                     const core::Vec3& target, double tolerance_m, double start_time,
                     HumanRandom& rng, const Corridor& corridor) {
  ReachPlan plan;
  plan.target = target;
  plan.tolerance_m = tolerance_m;
  const double width = 2.0 * tolerance_m;
  const std::size_t budget = std::min<std::size_t>(
      kMaxSubmovements, 1 + static_cast<std::size_t>(std::max(0, profile.max_corrections)));
  core::Vec3 from = start;
  double t = start_time;
  while (plan.count < budget) {
    const double distance = norm(sub(target, from));
    if (plan.count > 0 && distance <= tolerance_m) break;
    MinJerkVec3& move = plan.submovements[plan.count++];
    move.start = from;
    move.end = noisy_endpoint(profile, from, target, corridor, rng);
    move.start_time = t;
    move.duration =
        fitts_movement_time(profile, distance, planned_width(profile, distance, width, corridor));
    from = move.end;
    t = move.end_time() + profile.correction_latency_s;
  }
  plan.within_tolerance = norm(sub(target, plan.final_position())) <= tolerance_m;
  return plan;
}

std::size_t ReachPlan::submovement_at(double t) const {
  std::size_t i = 0;
  while (i + 1 < count && t >= submovements[i + 1].start_time) ++i;
  return i;
}

core::Vec3 ReachPlan::position(double t) const {
  return submovements[submovement_at(t)].position(t);
}
core::Vec3 ReachPlan::velocity(double t) const {
  return submovements[submovement_at(t)].velocity(t);
}

PoseReachPlan plan_pose_reach(const ParticipantProfile& profile, const core::Pose& start,
                              const core::Pose& target, double tolerance_m, double start_time,
                              HumanRandom& rng, const Corridor& corridor) {
  PoseReachPlan plan;
  plan.position = plan_reach(profile, start.p, target.p, tolerance_m, start_time, rng, corridor);
  const MinJerkVec3& primary = plan.position.submovements[0];
  plan.orientation = {start.q, target.q, primary.start_time, primary.duration};
  return plan;
}

}  // namespace bodyfollow::eval
