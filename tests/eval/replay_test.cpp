// Replay: a controller session recorded to a log file (scripted operator, mode switches in
// the middle) replays through the same step bit for bit from the configuration stored in
// the log; a tampered command is reported with its field and both values.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "../core/controller_rig.hpp"
#include "bodyfollow/config/app_config.hpp"
#include "bodyfollow/config/yaml_writer.hpp"
#include "bodyfollow/eval/replay.hpp"
#include "bodyfollow/eval/session_log.hpp"

namespace bodyfollow::eval {
namespace {

namespace fs = std::filesystem;
using core::Side;
using core::testing::Rig;

fs::path fresh_path(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("bodyfollow_replay_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path path = dir / name;
  fs::remove(path);
  return path;
}

// Records a scripted session of a few hundred ticks at 100 Hz into `path`.
void record_session(const fs::path& path) {
  config::AppConfig app;
  app.controller.modes = core::all_channels(core::ChannelMode::both);
  SessionMeta meta;
  meta.participant = "replay-test";
  meta.task = "scripted";
  meta.interface = "both";
  meta.modes = app.controller.modes;
  meta.config_yaml = config::to_yaml(app);
  meta.config_hash = config_hash(meta.config_yaml);
  meta.software_version = std::string(software_version());
  Rig rig(app.controller);
  SessionWriter writer(path, meta);
  TickRecord record;
  auto tick = [&] {
    record.t = rig.t;
    record.input = rig.input;
    record.robot = rig.robot;
    record.perception = rig.perception;
    record.result = rig.tick();
    ASSERT_TRUE(writer.write(record));
  };
  for (int i = 0; i < 20; ++i) tick();
  // Look left past the pan threshold, then tilt down: rotation and torso coupling.
  for (int i = 0; i < 40; ++i) {
    rig.head_to(0.02 * i, -0.01 * i);
    tick();
  }
  // Activate the left arm and push the hand forward past x_max: base translation.
  rig.hand(Side::left).grip = true;
  tick();
  rig.hand(Side::left).grip = false;
  for (int i = 0; i < 60; ++i) {
    rig.hand(Side::left).X_O_C.p.x += 0.01;
    rig.arm(Side::left).X_B_EE.p.x += 0.008;  // the arm follows, a little behind
    tick();
  }
  // Phase II style switch: base translation to the touchpad, then drive with it.
  rig.controller.set_modes({core::ChannelMode::both, core::ChannelMode::coupled,
                            core::ChannelMode::baseline, core::ChannelMode::baseline});
  rig.hand(Side::left).touchpad = {0.1, 0.9, true};
  for (int i = 0; i < 30; ++i) tick();
  rig.hand(Side::left).touchpad = {};
  rig.hand(Side::right).touchpad = {0.0, 0.8, true};  // torso step
  tick();
  rig.hand(Side::right).touchpad = {};
  // A rejected tick (time going back) is replayed too.
  rig.t -= 0.05;
  tick();
  rig.t += 0.06;
  for (int i = 0; i < 20; ++i) tick();
  writer.flush();
  EXPECT_EQ(writer.stats().dropped, 0u);
}

TEST(Replay, ARecordedSessionReplaysBitForBit) {
  const fs::path path = fresh_path("session.bflog");
  record_session(path);
  const Session s = read_session(path);
  ASSERT_GT(s.ticks.size(), 150u);
  // The session did exercise the rules (otherwise the comparison proves little).
  bool rotated = false;
  bool translated = false;
  bool rejected = false;
  for (const TickRecord& r : s.ticks) {
    rotated |= r.result.commands.base.wz != 0.0;
    translated |= r.result.explanation.base_vx.rule == core::Rule::eq5_arm_reach &&
                  r.result.commands.base.vx != 0.0;
    rejected |= r.result.status != core::StepStatus::ok;
  }
  EXPECT_TRUE(rotated);
  EXPECT_TRUE(translated);
  EXPECT_TRUE(rejected);

  const ReplayReport report = replay(controller_config_from(s.meta, path.string()), s.ticks);
  EXPECT_EQ(report.ticks, s.ticks.size());
  EXPECT_EQ(report.matches, s.ticks.size());
  EXPECT_TRUE(report.ok());
  EXPECT_FALSE(report.first_mismatch.has_value())
      << report.first_mismatch->field << ": " << report.first_mismatch->recorded << " vs "
      << report.first_mismatch->replayed;
}

TEST(Replay, ATamperedCommandIsReportedWithItsField) {
  const fs::path path = fresh_path("tampered.bflog");
  record_session(path);
  Session s = read_session(path);
  const std::size_t k = 70;
  const double recorded = s.ticks[k].result.commands.base.vx;
  s.ticks[k].result.commands.base.vx = std::nextafter(recorded, 1.0);  // one ulp
  const ReplayReport report = replay(controller_config_from(s.meta, path.string()), s.ticks);
  EXPECT_FALSE(report.ok());
  EXPECT_EQ(report.matches, s.ticks.size() - 1);
  ASSERT_TRUE(report.first_mismatch.has_value());
  EXPECT_EQ(report.first_mismatch->tick, k);
  EXPECT_EQ(report.first_mismatch->field, "result.commands.base.vx");
  EXPECT_NE(report.first_mismatch->recorded, report.first_mismatch->replayed);
}

TEST(Replay, RefusesAConfigurationWhoseHashDoesNotMatch) {
  SessionMeta meta;
  meta.config_yaml = config::to_yaml(config::AppConfig{});
  meta.config_hash = "0000000000000000";
  EXPECT_THROW((void)controller_config_from(meta, "x.bflog"), std::runtime_error);
}

}  // namespace
}  // namespace bodyfollow::eval
