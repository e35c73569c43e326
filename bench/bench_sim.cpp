// `bodyfollow bench sim`: physics-only steps per second and real-time factor of the simulated
// robot in every study scene (goal: cleaning >= 20x real time on one core), and the headless
// head-camera frame rate at 640x480 (goal: >= 30 fps), measured in one run.
#include <cstdio>
#include <ctime>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "bodyfollow/bench/bench.hpp"
#include "bodyfollow/bench/harness.hpp"
#include "bodyfollow/sim/mujoco_robot.hpp"
#include "bodyfollow/sim/scene_description.hpp"
#include "data_paths.hpp"

namespace bodyfollow::bench {
namespace {

struct SimBenchOptions {
  int batches = 15;
  double batch_seconds = 0.5;  // simulated time per batch
  int frames = 30;
  bool json = false;
};

struct SceneFigures {
  double steps_per_s = 0.0;
  double rtf = 0.0;
  double cpu_rtf =
      0.0;  // simulated / CPU seconds of this thread: one core's rate, whatever the load
};

// CPU time of the calling thread (s): on the shared machine the wall clock also counts the
// time other processes hold the core.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

SceneFigures measure_scene(const std::string& scene, const SimBenchOptions& o) {
  const std::filesystem::path root = app::data_dir();
  sim::SimConfig config;
  config.lasers.enabled = false;  // physics only
  sim::MujocoRobot robot(sim::scene_mjcf_path(root, scene), config);
  robot.advance(0.2);  // let objects settle onto their supports
  const double dt = config.physics_timestep;
  const int steps = static_cast<int>(o.batch_seconds / dt + 0.5);
  const auto step = [&](int) { robot.advance(dt); };
  const double cpu_start = thread_cpu_seconds();
  const double ns = median(sample_ns_per_call(step, o.batches, steps));
  const double cpu = thread_cpu_seconds() - cpu_start;
  SceneFigures f;
  f.steps_per_s = 1e9 / ns;
  f.rtf = f.steps_per_s * dt;
  f.cpu_rtf = static_cast<double>(o.batches) * steps * dt / cpu;
  return f;
}

void run_sim_bench(const SimBenchOptions& o) {
  nlohmann::json out;
  if (!o.json) {
    std::printf(
        "Physics only (no lasers, no camera), home pose held, step %.4f s, median of "
        "%d batches of %.2f s simulated\n",
        sim::SimConfig{}.physics_timestep, o.batches, o.batch_seconds);
  }
  for (const char* scene : sim::kSceneNames) {
    const SceneFigures f = measure_scene(scene, o);
    out[scene] = {{"rtf", f.rtf}, {"steps_per_s", f.steps_per_s}, {"cpu_rtf", f.cpu_rtf}};
    if (!o.json) {
      std::printf("  %-13s %9.0f steps/s  %6.1fx real time  (%.1fx per CPU second)%s\n", scene,
                  f.steps_per_s, f.rtf, f.cpu_rtf,
                  std::string(scene) == "cleaning" ? "  (goal >= 20x)" : "");
    }
  }

  const std::filesystem::path root = app::data_dir();
  sim::SimConfig config;
  config.lasers.enabled = false;
  sim::MujocoRobot robot(sim::scene_mjcf_path(root, "cleaning"), config);
  core::RgbImage image;
  if (robot.read_head_camera(image) != core::PortStatus::ok) {
    throw std::runtime_error("head camera unavailable: " + robot.camera_error());
  }
  // Each sample: advance one 30 Hz frame period of physics is excluded; render + read back.
  const auto render = [&](int) {
    (void)robot.read_head_camera(image);
    keep(image.rgb[0]);
  };
  const double frame_ns = median(sample_ns_per_call(render, o.frames, 1));
  const double fps = 1e9 / frame_ns;
  out["camera_fps"] = fps;
  out["camera_backend"] = robot.camera_backend();
  out["camera_resolution"] = {image.width, image.height};
  out["physics_timestep"] = config.physics_timestep;
  if (o.json) {
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::printf(
      "Head camera %dx%d (%s), render + read back, median of %d frames: %.1f fps "
      "(goal >= 30)\n",
      image.width, image.height, robot.camera_backend().c_str(), o.frames, fps);
}

}  // namespace

void add_sim_bench(CLI::App& bench) {
  auto options = std::make_shared<SimBenchOptions>();
  auto* cmd = bench.add_subcommand(
      "sim", "Simulator steps/s and real-time factor per scene, head-camera fps");
  cmd->add_option("--batches", options->batches, "Timed batches per scene (median reported)")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  cmd->add_option("--batch-seconds", options->batch_seconds, "Simulated seconds per batch")
      ->check(CLI::Range(0.01, 100.0))
      ->capture_default_str();
  cmd->add_option("--frames", options->frames, "Camera frames timed")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  cmd->add_flag(
      "--json", options->json,
      "Print JSON: {\"<scene>\": {\"rtf\", \"steps_per_s\", \"cpu_rtf\"}, \"camera_fps\", "
      "...}");
  cmd->callback([options] { run_sim_bench(*options); });
}

}  // namespace bodyfollow::bench
