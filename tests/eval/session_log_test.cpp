// Session logs of TickRecords: metadata round trip, the recovery report, clear errors, and
// kill -9 of a writer process at random moments through the real asynchronous writer.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "bodyfollow/eval/log_format.hpp"
#include "bodyfollow/eval/session_log.hpp"
#include "tick_samples.hpp"

namespace bodyfollow::eval {
namespace {

namespace fs = std::filesystem;

fs::path fresh_path(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("bodyfollow_session_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path path = dir / name;
  fs::remove(path);
  return path;
}

SessionMeta sample_meta() {
  SessionMeta m;
  m.participant = "P07";
  m.task = "shelf";
  m.interface = "coupled";
  m.modes.torso = core::ChannelMode::both;
  m.seed = 42;
  m.config_yaml = "robot:\n  control_rate: 100\n";
  m.config_hash = config_hash(m.config_yaml);
  m.software_version = std::string(software_version());
  m.urdf = "models/tiago_dual_omni/tiago_dual_omni.urdf";
  m.objects = {{"bottle", {1.0, 0.5, 0.8}, {0.3, 0.3, 0.1}}, {"cloth", {2.0, -1.0, 0.4}, {}}};
  return m;
}

TEST(SessionLog, RoundTripsMetadataAndRecords) {
  const fs::path path = fresh_path("roundtrip.bflog");
  {
    SessionWriter writer(path, sample_meta(), 64);
    for (std::uint64_t seq = 0; seq < 300; ++seq) {
      while (!writer.write(testing::sample_record(seq))) writer.flush();  // test only: retry
    }
  }
  const Session s = read_session(path);
  EXPECT_EQ(s.meta.participant, "P07");
  EXPECT_EQ(s.meta.modes.torso, core::ChannelMode::both);
  EXPECT_EQ(s.meta.modes.base_sideways, core::ChannelMode::coupled);
  EXPECT_EQ(s.meta.seed, 42u);
  EXPECT_EQ(s.meta.config_hash, config_hash("robot:\n  control_rate: 100\n"));
  ASSERT_EQ(s.meta.objects.size(), 2u);
  EXPECT_EQ(s.meta.objects[1].name, "cloth");
  EXPECT_EQ(s.meta.objects[0].target_size.x, 0.3);
  EXPECT_FALSE(s.meta.software_version.empty());
  ASSERT_EQ(s.ticks.size(), 300u);
  for (std::uint64_t seq = 0; seq < 300; ++seq) {
    ASSERT_TRUE(same_bits(s.ticks[seq], testing::sample_record(seq))) << seq;
  }
  EXPECT_EQ(s.recovery_summary(), "300 complete records, clean end");
}

TEST(SessionLog, ReportsTheDroppedPartialRecord) {
  const fs::path path = fresh_path("partial.bflog");
  {
    SessionWriter writer(path, sample_meta(), 64);
    for (std::uint64_t seq = 0; seq < 5; ++seq)
      ASSERT_TRUE(writer.write(testing::sample_record(seq)));
  }
  fs::resize_file(path, fs::file_size(path) - 100);
  const Session s = read_session(path);
  EXPECT_EQ(s.ticks.size(), 4u);
  EXPECT_EQ(s.recovery_summary(),
            "4 complete records, " +
                std::to_string(kRecordHeaderBytes + tick_payload_bytes() - 100) +
                " bytes of a partial record dropped");
}

TEST(SessionLog, NamesTheFileAndOffsetOfARecordThatDoesNotDecode) {
  const fs::path path = fresh_path("bad_record.bflog");
  const std::string meta = to_json(sample_meta());
  {
    LogFile file(path, meta);
    std::vector<std::uint8_t> payload(tick_payload_bytes());
    (void)encode_tick(testing::sample_record(0), payload);
    ASSERT_TRUE(file.append(kTickRecordType, payload));
    payload[10] = 7;  // a bool byte out of range, with a valid CRC
    ASSERT_TRUE(file.append(kTickRecordType, payload));
  }
  try {
    (void)read_session(path);
    FAIL() << "accepted a record that does not decode";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path.string()), std::string::npos) << what;
    const std::size_t second = 20 + meta.size() + kRecordHeaderBytes + tick_payload_bytes();
    EXPECT_NE(what.find("record 1 at byte " + std::to_string(second)), std::string::npos) << what;
  }
  EXPECT_THROW((void)read_session(fresh_path("missing.bflog")), std::runtime_error);
}

// kill -9 at random moments while a child streams TickRecords through the real asynchronous
// writer: every time, the log reads, each accepted record decodes and is exactly the one the
// child wrote with that index, and nothing corrupted is accepted.
TEST(SessionLog, SurvivesKillNineAtRandomPoints) {
  std::mt19937_64 rng(20261214);
  int truncated = 0;
  int with_records = 0;
  constexpr int kTrials = 110;
  for (int trial = 0; trial < kTrials; ++trial) {
    const fs::path path = fresh_path("kill_" + std::to_string(trial) + ".bflog");
    // The child reports (one byte on a pipe) once its writer exists, so the kill lands while
    // records stream even on a loaded machine; the moment after that is random.
    int ready[2];
    ASSERT_EQ(::pipe(ready), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      ::close(ready[0]);
      try {
        SessionWriter writer(path, sample_meta(), 256);
        const char byte = 1;
        (void)!::write(ready[1], &byte, 1);
        for (std::uint64_t seq = 0;; ++seq) {
          const TickRecord r = testing::sample_record(seq);
          while (!writer.write(r)) ::usleep(50);  // never skip an index
          if (seq % 8 == 7) ::usleep(100);        // fast, but leaves the parent some CPU
        }
      } catch (...) {
      }
      ::_exit(3);
    }
    ::close(ready[1]);
    char byte = 0;
    const ssize_t got = ::read(ready[0], &byte, 1);
    ::close(ready[0]);
    // Random moment: up to 40 ms, so kills land before the first drain (10 ms period), in
    // the middle of a batch write and between batches.
    ::usleep(static_cast<useconds_t>(std::uniform_int_distribution<int>(0, 40000)(rng)));
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "trial " << trial;
    ASSERT_EQ(got, 1) << "trial " << trial << ": the child did not start writing";
    ASSERT_TRUE(fs::exists(path)) << "trial " << trial;
    // The header was complete before the child reported ready, so the log must read.
    Session s;
    try {
      s = read_session(path);
    } catch (const std::runtime_error& e) {
      ADD_FAILURE() << "trial " << trial << ": " << e.what();
      continue;
    }
    EXPECT_NE(s.end, LogEnd::corrupt_record) << s.end_detail;
    if (s.end == LogEnd::truncated) ++truncated;
    if (!s.ticks.empty()) ++with_records;
    for (std::size_t i = 0; i < s.ticks.size(); ++i) {
      ASSERT_TRUE(same_bits(s.ticks[i], testing::sample_record(i)))
          << "trial " << trial << " record " << i;
    }
    fs::remove(path);
  }
  std::printf("kill -9 trials: %d, logs with records: %d, cut mid-record: %d\n", kTrials,
              with_records, truncated);
  EXPECT_GT(with_records, kTrials / 4);  // the kills did land while records were streaming
}

}  // namespace
}  // namespace bodyfollow::eval
