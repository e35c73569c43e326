// `bodyfollow bench display`: compose one 1280x720 operator-display frame (camera image
// scaled under the overlays, both mini-model views, text panels) and JPEG-encode it, as the
// render thread does for every streamed frame. Goal (issue 6): p99 <= 8 ms.
// Printed side by side in the same run: compose alone and encode alone.
#include <cstdio>
#include <ctime>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bodyfollow/bench/bench.hpp"
#include "bodyfollow/bench/harness.hpp"
#include "bodyfollow/gui/display_renderer.hpp"
#include "bodyfollow/gui/example_states.hpp"
#include "bodyfollow/gui/jpeg_encoder.hpp"
#include "data_paths.hpp"

namespace bodyfollow::bench {
namespace {

struct DisplayBenchOptions {
  std::string urdf = app::default_urdf().string();
  int frames = 400;
  int quality = 85;
  int camera_width = 640;  // the TIAGo head camera's size; scaled up to the frame
  int camera_height = 480;
  bool json = false;
};

double ms(const std::vector<double>& ns, double q) {
  return quantile(ns, q) * 1e-6;
}

// CPU time of this thread (ns): on a shared, loaded machine it shows the frame's own cost,
// where wall time also counts the time other processes held the core.
double thread_cpu_ns() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e9 + static_cast<double>(t.tv_nsec);
}

void run_display_bench(const DisplayBenchOptions& o) {
  const auto model = kinematics::RobotModel::from_urdf_file(o.urdf);
  const gui::ArmMarkerKinematics markers(model);
  std::vector<gui::DisplaySnapshot> states;
  for (std::size_t i = 0; i < gui::kExampleStateNames.size(); ++i) {
    states.push_back(gui::example_snapshot(static_cast<gui::ExampleState>(i), markers));
    states.back().camera = gui::synthetic_camera_image(o.camera_width, o.camera_height);
  }
  gui::DisplayRenderer renderer;  // 1280x720
  gui::JpegEncoder encoder(renderer.layout().width, renderer.layout().height, o.quality);
  std::size_t bytes = 0;
  // Warm-up: font caches, first-touch of the buffers.
  for (const auto& s : states) bytes += encoder.encode(renderer.render(s)).size();

  std::vector<double> total_ns, compose_ns, encode_ns, cpu_ns;
  for (int f = 0; f < o.frames; ++f) {
    const auto& s = states[static_cast<std::size_t>(f) % states.size()];
    gui::FrameView frame;
    const double cpu_start = thread_cpu_ns();
    compose_ns.push_back(sample_ns_per_call([&](int) { frame = renderer.render(s); }, 1, 1)[0]);
    encode_ns.push_back(sample_ns_per_call(
        [&](int) {
          const auto jpeg = encoder.encode(frame);
          bytes += jpeg.size();
          keep(jpeg);
        },
        1, 1)[0]);
    cpu_ns.push_back(thread_cpu_ns() - cpu_start);
    total_ns.push_back(compose_ns.back() + encode_ns.back());
  }
  const double mean_kb = static_cast<double>(bytes) /
                         static_cast<double>(o.frames + static_cast<int>(states.size())) / 1024.0;

  if (o.json) {
    nlohmann::json out{
        {"compose_encode_p99_ms", ms(total_ns, 0.99)},
        {"median_ms", ms(total_ns, 0.5)},
        {"compose_median_ms", ms(compose_ns, 0.5)},
        {"compose_p99_ms", ms(compose_ns, 0.99)},
        {"encode_median_ms", ms(encode_ns, 0.5)},
        {"encode_p99_ms", ms(encode_ns, 0.99)},
        {"cpu_median_ms", ms(cpu_ns, 0.5)},
        {"cpu_p99_ms", ms(cpu_ns, 0.99)},
        {"jpeg_kb", mean_kb},
        {"width", renderer.layout().width},
        {"height", renderer.layout().height},
        {"camera", std::to_string(o.camera_width) + "x" + std::to_string(o.camera_height)},
        {"frames", o.frames},
        {"goal_p99_ms", 8.0}};
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::printf("Operator display %dx%d (camera %dx%d scaled), %d frames over %zu example states\n",
              renderer.layout().width, renderer.layout().height, o.camera_width, o.camera_height,
              o.frames, states.size());
  std::printf("  %-28s median %6.2f ms   p99 %6.2f ms\n", "compose (Cairo)", ms(compose_ns, 0.5),
              ms(compose_ns, 0.99));
  std::printf("  %-28s median %6.2f ms   p99 %6.2f ms   (%.0f KiB/frame, q%d)\n",
              "JPEG encode (libturbojpeg)", ms(encode_ns, 0.5), ms(encode_ns, 0.99), mean_kb,
              o.quality);
  std::printf("  %-28s median %6.2f ms   p99 %6.2f ms   (goal: p99 <= 8 ms)\n", "compose + encode",
              ms(total_ns, 0.5), ms(total_ns, 0.99));
  std::printf("  %-28s median %6.2f ms   p99 %6.2f ms   (thread CPU time, same frames)\n",
              "compose + encode, CPU", ms(cpu_ns, 0.5), ms(cpu_ns, 0.99));
}

}  // namespace

void add_display_bench(CLI::App& bench) {
  auto options = std::make_shared<DisplayBenchOptions>();
  auto* cmd = bench.add_subcommand(
      "display", "Compose + JPEG encode of a 1280x720 operator-display frame (median, p99)");
  cmd->add_option("--frames", options->frames, "Timed frames")
      ->check(CLI::Range(10, 100000))
      ->capture_default_str();
  cmd->add_option("--quality", options->quality, "JPEG quality")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  cmd->add_option("--urdf", options->urdf, "Robot model")->capture_default_str();
  cmd->add_flag("--json", options->json,
                "Print JSON: {compose_encode_p99_ms, median_ms, compose_*, encode_*, ...}");
  cmd->callback([options] { run_display_bench(*options); });
}

}  // namespace bodyfollow::bench
