// `bodyfollow bench log`: the session log at a 500 Hz control tick with full TickRecords.
// The session writer (what the control loop uses: encode into a preallocated buffer, copy
// into the asynchronous writer's ring) beside encoding plus a synchronous write(2) from the
// control thread, in the same run: records/s sustained, drops, the logging CPU share of one
// core, and what the control thread pays per record (median and worst case).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "bodyfollow/bench/bench.hpp"
#include "bodyfollow/bench/harness.hpp"
#include "bodyfollow/eval/async_log_writer.hpp"
#include "bodyfollow/eval/log_file.hpp"
#include "bodyfollow/eval/session_log.hpp"
#include "bodyfollow/eval/tick_record.hpp"

namespace bodyfollow::bench {
namespace {

struct LogBenchOptions {
  double seconds = 4.0;
  int rate_hz = 500;
  std::string dir = std::filesystem::temp_directory_path().string();
  bool json = false;
};

struct PacedResult {
  std::vector<double> call_ns;  // control-thread cost per record
  double wall_s = 0.0;
  std::uint64_t records = 0;
};

// Calls `write(i)` at rate_hz for `seconds`, sleeping between ticks like a control loop.
template <class Write>
PacedResult run_paced(const LogBenchOptions& o, Write&& write) {
  PacedResult r;
  const auto period = std::chrono::nanoseconds(1'000'000'000LL / o.rate_hz);
  const auto ticks = static_cast<std::uint64_t>(o.seconds * o.rate_hz);
  r.call_ns.reserve(ticks);
  const auto start = std::chrono::steady_clock::now();
  auto next = start;
  for (std::uint64_t i = 0; i < ticks; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    write(i);
    const auto t1 = std::chrono::steady_clock::now();
    r.call_ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
    next += period;
    std::this_thread::sleep_until(next);
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.records = ticks;
  return r;
}

void run_log_bench(const LogBenchOptions& o) {
  namespace fs = std::filesystem;
  const fs::path async_path =
      fs::path(o.dir) / ("bodyfollow_bench_async_" + std::to_string(::getpid()) + ".bflog");
  const fs::path sync_path =
      fs::path(o.dir) / ("bodyfollow_bench_sync_" + std::to_string(::getpid()) + ".bflog");
  // A full tick record; the loop changes its time and a few values each tick, as a session
  // loop refilling it in place would.
  eval::TickRecord record;
  record.scene.object_count = 4;
  auto refill = [&record](std::uint64_t i) {
    record.t = 0.002 * static_cast<double>(i);
    record.robot.torso = 0.15 + 1e-6 * static_cast<double>(i % 1000);
    record.result.commands.base.vx = 1e-4 * static_cast<double>(i % 500);
    record.scene.p_W_EE[0].x = 1e-5 * static_cast<double>(i);
  };
  const std::size_t record_bytes = eval::tick_payload_bytes();
  eval::SessionMeta meta;
  meta.participant = "bench";
  meta.task = "bench log";

  eval::AsyncLogStats stats;
  PacedResult async_run;
  double writer_cpu = 0.0;
  std::uint64_t async_bytes = 0;
  {
    eval::SessionWriter writer(async_path, meta, 4096);
    async_run = run_paced(o, [&](std::uint64_t i) {
      refill(i);
      (void)writer.write(record);
    });
    writer.flush();
    stats = writer.stats();
    writer_cpu = writer.writer_cpu_seconds();
  }
  async_bytes = fs::file_size(async_path);
  PacedResult sync_run;
  {
    eval::LogFile file(sync_path, eval::to_json(meta));
    std::vector<std::uint8_t> payload(record_bytes);
    sync_run = run_paced(o, [&](std::uint64_t i) {
      refill(i);
      const std::size_t n = eval::encode_tick(record, payload);
      (void)file.append(eval::kTickRecordType, {payload.data(), n});
    });
  }
  fs::remove(async_path);
  fs::remove(sync_path);

  // The logging cost per tick: the writer thread's CPU plus the control thread's encoding and
  // copy into the ring (the paced loop's own sleeping and timing are not logging).
  double copy_s = 0.0;
  for (const double ns : async_run.call_ns) copy_s += 1e-9 * ns;
  const double cpu_share = 100.0 * (writer_cpu + copy_s) / async_run.wall_s;
  const double per_tick_us = 1e6 * (writer_cpu + copy_s) / static_cast<double>(async_run.records);
  double sync_s = 0.0;
  for (const double ns : sync_run.call_ns) sync_s += 1e-9 * ns;
  const double sync_share = 100.0 * sync_s / sync_run.wall_s;
  const double rate = static_cast<double>(stats.written) / async_run.wall_s;
  if (o.json) {
    std::cout << nlohmann::json{{"rate_hz", o.rate_hz},
                                {"record_bytes", record_bytes},
                                {"seconds", async_run.wall_s},
                                {"async",
                                 {{"records_per_s", rate},
                                  {"written", stats.written},
                                  {"dropped", stats.dropped},
                                  {"write_errors", stats.write_errors},
                                  {"bytes", async_bytes},
                                  {"cpu_percent_of_one_core", cpu_share},
                                  {"cpu_us_per_tick", per_tick_us},
                                  {"control_thread_median_ns", median(async_run.call_ns)},
                                  {"control_thread_max_ns", quantile(async_run.call_ns, 1.0)}}},
                                {"sync_write",
                                 {{"cpu_percent_of_one_core", sync_share},
                                  {"control_thread_median_ns", median(sync_run.call_ns)},
                                  {"control_thread_max_ns", quantile(sync_run.call_ns, 1.0)}}}}
                     .dump(2)
              << "\n";
    return;
  }
  std::printf("session log at %d Hz, full tick records (%zu-byte payload), %.1f s\n", o.rate_hz,
              record_bytes, async_run.wall_s);
  std::printf("  async writer: %.0f records/s written, %llu dropped, %llu write errors\n", rate,
              static_cast<unsigned long long>(stats.dropped),
              static_cast<unsigned long long>(stats.write_errors));
  std::printf(
      "  logging CPU (writer thread + encoding and copy into the ring): %.2f %% of one core, "
      "%.2f us per tick\n",
      cpu_share, per_tick_us);
  std::printf("  encode + sync write(2) on the control thread instead: %.2f %% of one core\n",
              sync_share);
  std::printf("  control thread per record:  async median %.0f ns, max %.0f ns\n",
              median(async_run.call_ns), quantile(async_run.call_ns, 1.0));
  std::printf("                              sync write(2) median %.0f ns, max %.0f ns\n",
              median(sync_run.call_ns), quantile(sync_run.call_ns, 1.0));
  std::printf("  goal: < 2 %% of one core, 0 dropped\n");
}

}  // namespace

void add_log_bench(CLI::App& bench) {
  auto o = std::make_shared<LogBenchOptions>();
  auto* cmd = bench.add_subcommand(
      "log", "Session log at a 500 Hz tick, full tick records: async writer vs synchronous write");
  cmd->add_option("--seconds", o->seconds, "Duration of each run")
      ->check(CLI::Range(0.1, 600.0))
      ->capture_default_str();
  cmd->add_option("--rate", o->rate_hz, "Control tick rate, Hz")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  cmd->add_option("--dir", o->dir, "Folder for the temporary log files")->capture_default_str();
  cmd->add_flag("--json", o->json, "Print JSON");
  cmd->callback([o] { run_log_bench(*o); });
}

}  // namespace bodyfollow::bench
