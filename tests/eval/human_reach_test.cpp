// The sub-movement reach planner (Meyer et al. 1988): reaches tolerance, continuity, rest.
#include "bodyfollow/eval/human_reach.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "bodyfollow/eval/human_fitts.hpp"

namespace bodyfollow::eval {
namespace {

const core::Vec3 kStart{0.3, -0.2, 1.0};
const core::Vec3 kTarget{0.7, 0.1, 1.2};

TEST(HumanReach, ReachesToleranceForAlmostEveryParticipantAndTrial) {
  int reached = 0, total = 0, corrected = 0;
  for (std::uint64_t seed = 0; seed < 500; ++seed) {
    const ParticipantProfile p = sample_participant_profile(seed);
    HumanRandom rng(seed);
    const ReachPlan plan = plan_reach(p, kStart, kTarget, 0.01, 0.0, rng);
    ++total;
    if (plan.within_tolerance) {
      ++reached;
      EXPECT_LE(norm(sub(plan.final_position(), kTarget)), 0.01);
    }
    if (plan.count > 1) ++corrected;
  }
  // With a 1 cm tolerance on a 0.54 m reach the primary rarely lands inside (SD ~3 cm), so
  // corrections happen; within four corrections the hand should nearly always get there.
  EXPECT_GE(reached, total * 99 / 100);
  EXPECT_GE(corrected, total * 9 / 10);
}

// A long approach between open fingers that leave a 26 mm gap around a bottle: 0.3 m straight
// ahead, where the primary sub-movement's usual spread (about 18 mm SD) would not fit the gap.
// Across the corridor it must (4.133 SD <= 26 mm); along it the spread stays the usual one;
// the movement is slower.
TEST(HumanReach, ACorridorNarrowsTheSpreadAcrossItOnly) {
  const core::Vec3 start{0.0, 0.0, 0.0}, target{0.3, 0.0, 0.0};
  const Corridor corridor{{0.0, 1.0, 0.0}, 0.026};
  double across = 0.0, along = 0.0, free_across = 0.0;
  double free_time = 0.0, steered_time = 0.0;
  const int n = 2000;
  for (int seed = 0; seed < n; ++seed) {
    const ParticipantProfile p = sample_participant_profile(static_cast<std::uint64_t>(seed));
    HumanRandom a(static_cast<std::uint64_t>(seed)), b(static_cast<std::uint64_t>(seed));
    const ReachPlan free = plan_reach(p, start, target, 0.008, 0.0, a);
    const ReachPlan steered = plan_reach(p, start, target, 0.008, 0.0, b, corridor);
    const core::Vec3 e = steered.submovements[0].end;
    across += e.y * e.y;
    const double aimed = 0.3 * (1.0 - p.primary_undershoot_rel);
    along += (e.x - aimed) * (e.x - aimed);
    free_across += free.submovements[0].end.y * free.submovements[0].end.y;
    free_time += free.submovements[0].duration;
    steered_time += steered.submovements[0].duration;
  }
  const double sd_across = std::sqrt(across / n), sd_along = std::sqrt(along / n);
  const double sd_free = std::sqrt(free_across / n);
  std::cout << "primary SD across " << sd_across << " m (free " << sd_free << "), along "
            << sd_along << " m; mean duration " << steered_time / n << " s (free " << free_time / n
            << ")\n";
  EXPECT_LE(4.133 * sd_across, 0.026 * 1.05);
  EXPECT_GT(sd_free, 1.5 * sd_across);  // without it the spread would not fit
  EXPECT_GT(sd_along, 1.5 * sd_across);
  EXPECT_GT(steered_time, free_time);
}

TEST(HumanReach, LooseToleranceNeedsNoCorrection) {
  const ParticipantProfile p;
  HumanRandom rng(5);
  const ReachPlan plan = plan_reach(p, kStart, kTarget, 0.5, 1.0, rng);
  EXPECT_EQ(plan.count, 1u);
  EXPECT_TRUE(plan.within_tolerance);
  EXPECT_DOUBLE_EQ(plan.end_time() - plan.start_time(),
                   fitts_movement_time(p, norm(sub(kTarget, kStart)), 1.0));
}

TEST(HumanReach, PathIsContinuousAndRestsBetweenSubmovements) {
  const ParticipantProfile p;
  HumanRandom rng(11);
  const ReachPlan plan = plan_reach(p, kStart, kTarget, 0.005, 0.5, rng);
  ASSERT_GT(plan.count, 1u);
  EXPECT_EQ(plan.position(0.0), kStart);
  core::Vec3 previous = plan.position(0.5);
  for (double t = 0.5; t < plan.end_time() + 0.5; t += 0.001) {
    const core::Vec3 now = plan.position(t);
    EXPECT_LT(norm(sub(now, previous)), 0.01) << t;  // no jump larger than 1 cm per ms
    previous = now;
  }
  // Between sub-movements (the correction latency) the hand is at rest.
  const double gap = plan.submovements[0].end_time() + 0.5 * p.correction_latency_s;
  EXPECT_DOUBLE_EQ(norm(plan.velocity(gap)), 0.0);
  EXPECT_EQ(plan.position(gap), plan.submovements[0].end);
  EXPECT_EQ(plan.position(plan.end_time() + 1.0), plan.final_position());
  // Corrections start a latency after the previous sub-movement ended.
  for (std::size_t i = 1; i < plan.count; ++i) {
    EXPECT_DOUBLE_EQ(plan.submovements[i].start_time,
                     plan.submovements[i - 1].end_time() + p.correction_latency_s);
  }
}

TEST(HumanReach, SameSeedSamePlan) {
  const ParticipantProfile p = sample_participant_profile(4);
  HumanRandom a(9), b(9);
  const ReachPlan pa = plan_reach(p, kStart, kTarget, 0.01, 0.0, a);
  const ReachPlan pb = plan_reach(p, kStart, kTarget, 0.01, 0.0, b);
  ASSERT_EQ(pa.count, pb.count);
  for (std::size_t i = 0; i < pa.count; ++i)
    EXPECT_EQ(pa.submovements[i].end, pb.submovements[i].end);
}

TEST(HumanReach, PrimaryEndpointSpreadScalesWithDistance) {
  // Meyer et al.: the primary sub-movement's endpoint SD is proportional to distance.
  ParticipantProfile p;
  p.primary_undershoot_rel = 0.0;
  for (double distance : {0.2, 0.6}) {
    HumanRandom rng(1);
    double sum2 = 0.0;
    const int n = 4000;
    for (int i = 0; i < n; ++i) {
      const ReachPlan plan = plan_reach(p, {}, {distance, 0.0, 0.0}, 0.5 * distance, 0.0, rng);
      const double e = plan.submovements[0].end.y;
      sum2 += e * e;
    }
    EXPECT_NEAR(std::sqrt(sum2 / n), p.primary_endpoint_sd_rel * distance,
                0.05 * p.primary_endpoint_sd_rel * distance);
  }
}

TEST(HumanReach, PoseReachTurnsDuringThePrimaryAndHolds) {
  const ParticipantProfile p;
  HumanRandom rng(2);
  const core::Quat turned{std::cos(0.4), 0.0, std::sin(0.4), 0.0};
  const PoseReachPlan plan = plan_pose_reach(p, {kStart, {}}, {kTarget, turned}, 0.01, 0.0, rng);
  const double primary_end = plan.position.submovements[0].end_time();
  EXPECT_EQ(plan.pose(0.0).q, core::Quat{});
  EXPECT_NEAR(angle_between(plan.pose(primary_end).q, turned), 0.0, 1e-7);
  EXPECT_NEAR(angle_between(plan.pose(plan.end_time()).q, turned), 0.0, 1e-7);
  EXPECT_EQ(plan.pose(plan.end_time()).p, plan.position.final_position());
}

// How long the modelled reaches take against Fitts' prediction for the whole movement, over a
// population, for several distances and tolerances (printed: docs/participants.md quotes these
// lines). Published Fitts coefficients describe whole movements, corrections included; the
// model should stay near them rather than add the corrections on top.
TEST(HumanReach, PopulationReachTimesAgainstFitts) {
  struct Case {
    double distance;
    double tolerance;
  };
  for (const Case c : {Case{0.54, 0.005}, Case{0.54, 0.01}, Case{0.54, 0.03}, Case{0.25, 0.01},
                       Case{0.25, 0.03}}) {
    double total_time = 0.0, fitts_time = 0.0, submovements = 0.0;
    const int n = 1000;
    for (int seed = 0; seed < n; ++seed) {
      const ParticipantProfile p = sample_participant_profile(static_cast<std::uint64_t>(seed));
      HumanRandom rng(static_cast<std::uint64_t>(seed) + 1000);
      const ReachPlan plan = plan_reach(p, {}, {c.distance, 0.0, 0.0}, c.tolerance, 0.0, rng);
      total_time += plan.end_time();
      fitts_time += fitts_movement_time(p, c.distance, 2.0 * c.tolerance);
      submovements += static_cast<double>(plan.count);
    }
    const double ratio = total_time / fitts_time;
    std::cout << "reach " << c.distance << " m, tolerance " << c.tolerance << " m, " << n
              << " participants: mean sub-movements " << submovements / n << ", mean time "
              << total_time / n << " s, mean Fitts time " << fitts_time / n << " s, ratio " << ratio
              << "\n";
    EXPECT_GT(ratio, 0.8) << c.distance << " " << c.tolerance;
    EXPECT_LT(ratio, 1.35) << c.distance << " " << c.tolerance;
  }
}

}  // namespace
}  // namespace bodyfollow::eval
