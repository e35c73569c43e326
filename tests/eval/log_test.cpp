// The session log survives crashes: every complete record reads back, no corrupted record is
// accepted, and writing never blocks or allocates on the control thread.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "allocation_counter.hpp"
#include "bodyfollow/eval/async_log_writer.hpp"
#include "bodyfollow/eval/log_file.hpp"
#include "bodyfollow/eval/log_format.hpp"
#include "bodyfollow/eval/log_reader.hpp"

namespace bodyfollow::eval {
namespace {

namespace fs = std::filesystem;

fs::path fresh_path(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("bodyfollow_log_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path path = dir / name;
  fs::remove(path);
  return path;
}

// Deterministic payload for record `seq`: its number, then bytes derived from it.
std::vector<std::uint8_t> payload_for(std::uint64_t seq) {
  std::vector<std::uint8_t> p(8 + (seq * 37) % 193);
  for (int i = 0; i < 8; ++i)
    p[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(seq >> (8 * i));
  for (std::size_t i = 8; i < p.size(); ++i) p[i] = static_cast<std::uint8_t>(seq * 31 + i);
  return p;
}

void expect_records_are_the_sequence(const LogContents& log) {
  for (std::size_t i = 0; i < log.records.size(); ++i) {
    ASSERT_EQ(log.records[i].type, 7);
    ASSERT_EQ(log.records[i].payload, payload_for(i)) << "record " << i;
  }
}

TEST(LogFormat, Crc32MatchesTheStandardCheckValue) {
  const std::string check = "123456789";  // the CRC-32/IEEE check value is 0xCBF43926
  EXPECT_EQ(crc32({reinterpret_cast<const std::uint8_t*>(check.data()), check.size()}),
            0xCBF43926u);
}

TEST(LogFormat, Crc32ChainsAcrossPiecesAndEmptyOnes) {
  // A record's CRC runs over its type and then its payload, which may be empty.
  const std::string check = "123456789";
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(check.data());
  std::uint32_t crc = crc32({bytes, 4});
  crc = crc32(std::span<const std::uint8_t>{}, crc);
  crc = crc32({bytes + 4, 5}, crc);
  EXPECT_EQ(crc, 0xCBF43926u);
}

TEST(LogFile, RoundTripsRecordsAndMetadata) {
  const fs::path path = fresh_path("roundtrip.bflog");
  {
    LogFile file(path, R"({"participant":"P01"})");
    for (std::uint64_t seq = 0; seq < 50; ++seq) ASSERT_TRUE(file.append(7, payload_for(seq)));
    ASSERT_TRUE(file.append(7, {}));  // empty payloads are records too
  }
  LogContents log = read_log(path);
  EXPECT_EQ(log.meta_json, R"({"participant":"P01"})");
  EXPECT_EQ(log.end, LogEnd::clean);
  ASSERT_EQ(log.records.size(), 51u);
  log.records.pop_back();
  expect_records_are_the_sequence(log);
  EXPECT_EQ(log.recovered_bytes, log.file_bytes);
}

TEST(LogFile, NeverOverwritesAnExistingLog) {
  const fs::path path = fresh_path("existing.bflog");
  { LogFile file(path, "{}"); }
  EXPECT_THROW(LogFile(path, "{}"), std::runtime_error);
}

TEST(LogReader, EveryTruncationPointRecoversTheCompletePrefix) {
  const fs::path path = fresh_path("truncate.bflog");
  std::vector<std::uint64_t> record_ends;
  {
    LogFile file(path, "{}");
    for (std::uint64_t seq = 0; seq < 6; ++seq) {
      ASSERT_TRUE(file.append(7, payload_for(seq)));
      record_ends.push_back(file.bytes_written());
    }
  }
  std::ifstream in(path, std::ios::binary);
  const std::vector<std::uint8_t> full((std::istreambuf_iterator<char>(in)), {});
  const std::size_t header_end = record_ends.front() - (kRecordHeaderBytes + payload_for(0).size());
  for (std::size_t size = header_end; size <= full.size(); ++size) {
    const LogContents log = parse_log({full.data(), size}, "cut");
    const auto complete = static_cast<std::size_t>(
        std::upper_bound(record_ends.begin(), record_ends.end(), size) - record_ends.begin());
    ASSERT_EQ(log.records.size(), complete) << "cut at " << size;
    const bool on_boundary = size == header_end || std::find(record_ends.begin(), record_ends.end(),
                                                             size) != record_ends.end();
    EXPECT_EQ(log.end, on_boundary ? LogEnd::clean : LogEnd::truncated) << "cut at " << size;
    expect_records_are_the_sequence(log);
  }
}

TEST(LogReader, ACorruptedRecordIsNeverAccepted) {
  const fs::path path = fresh_path("corrupt.bflog");
  std::vector<std::uint64_t> record_ends;
  {
    LogFile file(path, "{}");
    for (std::uint64_t seq = 0; seq < 10; ++seq) {
      ASSERT_TRUE(file.append(7, payload_for(seq)));
      record_ends.push_back(file.bytes_written());
    }
  }
  std::ifstream in(path, std::ios::binary);
  const std::vector<std::uint8_t> full((std::istreambuf_iterator<char>(in)), {});
  // Flip one bit anywhere inside records 4..9: reading stops before the damaged record.
  for (std::uint64_t byte = record_ends[3]; byte < full.size(); byte += 3) {
    std::vector<std::uint8_t> copy = full;
    copy[byte] = static_cast<std::uint8_t>(copy[byte] ^ 0x10);
    const LogContents log = parse_log(copy, "damaged");
    const auto damaged_record = static_cast<std::size_t>(
        std::upper_bound(record_ends.begin(), record_ends.end(), byte) - record_ends.begin());
    EXPECT_LE(log.records.size(), damaged_record) << "flip at " << byte;
    EXPECT_NE(log.end, LogEnd::clean) << "flip at " << byte;
    expect_records_are_the_sequence(log);
  }
}

TEST(LogReader, RejectsFilesThatAreNotLogs) {
  const fs::path path = fresh_path("not_a_log.bflog");
  std::ofstream(path) << "hello, world, this is text";
  EXPECT_THROW((void)read_log(path), std::runtime_error);
  EXPECT_THROW((void)read_log(fresh_path("missing.bflog")), std::runtime_error);
}

TEST(AsyncLogWriter, WritesEverythingItAccepted) {
  const fs::path path = fresh_path("async.bflog");
  {
    AsyncLogWriter writer(path, "{}", 64, 256);
    for (std::uint64_t seq = 0; seq < 2000; ++seq) {
      while (!writer.try_write(7, payload_for(seq))) writer.flush();  // test only: retry
    }
    writer.flush();
    const AsyncLogStats stats = writer.stats();
    EXPECT_EQ(stats.written + stats.dropped, 2000u + stats.dropped);
    EXPECT_EQ(stats.write_errors, 0u);
  }
  const LogContents log = read_log(path);
  EXPECT_EQ(log.end, LogEnd::clean);
  ASSERT_EQ(log.records.size(), 2000u);
  expect_records_are_the_sequence(log);
}

TEST(AsyncLogWriter, CountsOversizedRecordsAsDropped) {
  AsyncLogWriter writer(fresh_path("oversized.bflog"), "{}", 8, 16);
  const std::vector<std::uint8_t> big(17, 1);
  EXPECT_FALSE(writer.try_write(1, big));
  EXPECT_EQ(writer.stats().dropped, 1u);
}

TEST(AsyncLogWriter, TryWriteAllocatesNothing) {
  AsyncLogWriter writer(fresh_path("noalloc.bflog"), "{}", 1024, 256);
  const std::vector<std::uint8_t> payload = payload_for(3);
  const bodyfollow::testing::AllocationScope scope;
  for (int i = 0; i < 500; ++i) (void)writer.try_write(7, payload);
  EXPECT_EQ(scope.allocations(), 0u);
}

// kill -9 at random moments while records stream through the real asynchronous writer: the
// log always reads back as a gap-free prefix of what was sent, never a corrupted record.
TEST(AsyncLogWriter, SurvivesKillNineAtRandomPoints) {
  std::mt19937_64 rng(99);
  int truncated_tails = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const fs::path path = fresh_path("kill_" + std::to_string(trial) + ".bflog");
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      try {
        AsyncLogWriter writer(path, R"({"trial":1})", 256, 256);
        for (std::uint64_t seq = 0;; ++seq) {
          while (!writer.try_write(7, payload_for(seq))) ::usleep(50);
        }
      } catch (...) {
      }
      ::_exit(3);  // never return into the test runner from the child
    }
    ::usleep(static_cast<useconds_t>(std::uniform_int_distribution<int>(2000, 15000)(rng)));
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status));
    if (!fs::exists(path)) continue;  // killed before the file was created
    LogContents log;
    try {
      log = read_log(path);
    } catch (const std::runtime_error&) {
      // Killed inside the header write: only acceptable while the header is incomplete.
      EXPECT_LT(fs::file_size(path), 16u + 11u + 4u) << "trial " << trial;
      continue;
    }
    EXPECT_NE(log.end, LogEnd::corrupt_record) << log.end_detail;
    if (log.end == LogEnd::truncated) ++truncated_tails;
    expect_records_are_the_sequence(log);
    fs::remove(path);
  }
  // Informational: how often the kill landed mid-record (both outcomes are correct).
  std::printf("kill -9 trials: 120, tails cut mid-record: %d\n", truncated_tails);
}

}  // namespace
}  // namespace bodyfollow::eval
