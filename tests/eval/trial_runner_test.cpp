// run_trial end to end on the MuJoCo scenes (issue 9): a guarded trial with the simulated
// participant completes, is deterministic to the byte, and moves the body with touchpad
// presses in the baseline interface and without them under coupled control. Slow (real
// physics): label `trial`, run alone with `ctest -L trial`.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "bodyfollow/eval/participant_profile.hpp"
#include "bodyfollow/eval/trial_runner.hpp"

namespace bodyfollow::eval {
namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "bodyfollow_trial_test";
  std::filesystem::create_directories(dir);
  auto path = dir / name;
  path.replace_extension(".bflog");
  std::filesystem::remove(path);
  return path;
}

TrialSpec spec(const std::string& scene, const std::string& interface, double limit,
               const std::string& log) {
  TrialSpec s;
  s.scene = scene;
  s.interface = interface;
  s.phase.push_back('I');  // (= "I": GCC 12 -Wrestrict misfires on the literal here)
  s.seed = 3;
  s.profile = sample_participant_profile(3);
  s.time_limit_s = limit;
  s.data_dir = BODYFOLLOW_SOURCE_DIR;
  s.log_path = scratch(log);
  return s;
}

std::vector<char> bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

int touchpad_presses(const Measures& m) {
  int n = 0;
  for (const int k : m.presses.by_direction) n += k;
  return n;
}

TEST(TrialRunner, CoupledTrainingCompletesWithoutTouchpad) {
  const TrialResult r = run_trial(spec("training", "coupled", 200.0, "coupled_training"));
  EXPECT_TRUE(r.completed) << r.failure;
  EXPECT_EQ(r.failure, "");
  ASSERT_EQ(r.subtasks.size(), 1u);
  EXPECT_TRUE(r.subtasks[0].completed);
  EXPECT_EQ(touchpad_presses(r.measures), 0);
  EXPECT_GT(r.subtasks[0].coupled_time_s, 0.0);  // the body moved by looking and reaching
  EXPECT_NEAR(r.task_time_s, r.measures.completion_time, 0.02);
}

TEST(TrialRunner, BaselineMovesTheBodyWithTouchpadPresses) {
  // The training bottle stands to the robot's left: the participant drives sideways first.
  const TrialResult r = run_trial(spec("training", "baseline", 30.0, "baseline_training"));
  EXPECT_GT(touchpad_presses(r.measures), 0);
  double coupled = 0.0;
  for (const double s : r.measures.coupled) coupled += s;
  EXPECT_EQ(coupled, 0.0);
}

// Two trials of seed 1's study (trials.csv and participants.csv seeds) that once failed.
TrialSpec study_trial(const std::string& scene, std::uint64_t seed, std::uint64_t participant,
                      const std::string& log) {
  TrialSpec s = spec(scene, "coupled", 120.0, log);
  s.seed = seed;
  s.profile = sample_participant_profile(participant);
  return s;
}

TEST(TrialRunner, TheOpenGripperIsLinedUpWithTheBottleBeforeTheGrasp) {
  // Participant 6, organizing: the arm held the hand 0.2 rad off its planned orientation at
  // the pre-grasp, and approached along the planned heading a fingertip knocked the bottle
  // over (knocked_over:bottle during grasp, before the line-up step).
  const TrialResult r = run_trial(
      study_trial("organizing", 7190187776138151153ULL, 3503661584745080818ULL, "line_up"));
  EXPECT_TRUE(r.completed) << r.failure;
}

TEST(TrialRunner, ALoweredBottleIsLetGoWhenItRestsOnItsPlace) {
  // Participant 12, training: the bottle touched down at a lean of 0.12 rad; pressed on, it
  // pivoted in the grasp to 0.27 rad and fell over once let go (knocked_over:bottle during
  // back_off, before the participant let go at the touch-down).
  const TrialResult r = run_trial(
      study_trial("training", 7427323885531862004ULL, 2558665151083100388ULL, "touch_down"));
  EXPECT_TRUE(r.completed) << r.failure;
}

TEST(TrialRunner, SameSpecGivesTheSameLogBytes) {
  TrialSpec a = spec("collecting", "coupled", 15.0, "det_a");
  TrialSpec b = a;
  b.log_path = scratch("det_b");
  const TrialResult ra = run_trial(a);
  const TrialResult rb = run_trial(b);
  const std::vector<char> la = bytes(a.log_path), lb = bytes(b.log_path);
  ASSERT_GT(la.size(), 1000u);
  EXPECT_TRUE(la == lb) << "logs differ: " << la.size() << " vs " << lb.size() << " bytes";
  EXPECT_EQ(ra.failure, rb.failure);
  EXPECT_EQ(ra.task_time_s, rb.task_time_s);
  EXPECT_EQ(ra.measures.ticks, rb.measures.ticks);
}

TEST(TrialRunner, ATimeLimitIsARecordedFailureNotAnException) {
  const TrialResult r = run_trial(spec("organizing", "coupled", 3.0, "time_limit"));
  EXPECT_FALSE(r.completed);
  EXPECT_EQ(r.failure.rfind("time_out:", 0), 0u) << r.failure;
  EXPECT_EQ(r.failure.find(','), std::string::npos);
  EXPECT_NEAR(r.sim_time_s, 3.0, 0.05);
}

TEST(TrialRunner, SetUpErrorsThrow) {
  EXPECT_THROW((void)run_trial(spec("kitchen", "coupled", 1.0, "bad_scene")), std::runtime_error);
  EXPECT_THROW((void)run_trial(spec("training", "telepathy", 1.0, "bad_interface")),
               std::runtime_error);
}

}  // namespace
}  // namespace bodyfollow::eval
