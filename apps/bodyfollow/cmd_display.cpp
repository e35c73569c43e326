// `bodyfollow display render|video`: draws one of the defined example states to a PNG (and
// optionally a JPEG), e.g. for docs/images/, or a short MP4 of it.
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "bodyfollow/gui/desktop_window.hpp"
#include "bodyfollow/gui/display_renderer.hpp"
#include "bodyfollow/gui/example_states.hpp"
#include "bodyfollow/gui/jpeg_encoder.hpp"
#include "bodyfollow/gui/mp4_writer.hpp"
#include "commands.hpp"
#include "data_paths.hpp"

namespace bodyfollow::app {
namespace {

struct DisplayRenderOptions {
  std::string state = "baseline_touchpad";
  std::string out = "display.png";
  std::string urdf;
  int width = 1280;
  int height = 720;
  bool headset_eye = false;
  std::string jpeg;      // render: also write this JPEG
  double seconds = 3.0;  // video
  double fps = 30.0;     // video
  std::string codec = "libx264";
};

std::string state_list() {
  std::string names;
  for (auto name : gui::kExampleStateNames) {
    if (!names.empty()) names += ", ";
    names += name;
  }
  return names;
}

gui::ExampleState parse_state(const std::string& name) {
  const auto state = gui::find_example_state(name);
  if (!state) {
    throw std::invalid_argument("unknown state '" + name + "' (expected one of " + state_list() +
                                ")");
  }
  return *state;
}

gui::DisplayLayout layout_of(const DisplayRenderOptions& o) {
  if (o.headset_eye) return gui::DisplayLayout::headset_eye();
  gui::DisplayLayout layout;
  layout.width = o.width;
  layout.height = o.height;
  return layout;
}

gui::DisplaySnapshot load_example(const DisplayRenderOptions& o) {
  const gui::ExampleState state = parse_state(o.state);
  const auto model = kinematics::RobotModel::from_urdf_file(
      o.urdf.empty() ? default_urdf() : std::filesystem::path(o.urdf));
  return gui::example_snapshot(state, gui::ArmMarkerKinematics(model));
}

void render_example(const DisplayRenderOptions& o) {
  const gui::DisplaySnapshot snapshot = load_example(o);
  gui::DisplayRenderer renderer(layout_of(o));
  const gui::FrameView frame = renderer.render(snapshot);
  renderer.write_png(o.out);
  std::printf("wrote %s (%dx%d, state %s)\n", o.out.c_str(), frame.width, frame.height,
              o.state.c_str());
  if (!o.jpeg.empty()) {
    gui::JpegEncoder encoder(frame.width, frame.height);
    const auto bytes = encoder.encode(frame);
    if (bytes.empty()) throw std::runtime_error(std::string("JPEG: ") + encoder.error());
    std::FILE* f = std::fopen(o.jpeg.c_str(), "wb");
    if (f == nullptr || std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size()) {
      if (f != nullptr) std::fclose(f);
      throw std::runtime_error("cannot write " + o.jpeg);
    }
    std::fclose(f);
    std::printf("wrote %s (%zu bytes)\n", o.jpeg.c_str(), bytes.size());
  }
}

// A short clip of an example state with its timer running and the inputs pulsing.
void render_video(const DisplayRenderOptions& o) {
  gui::DisplaySnapshot snapshot = load_example(o);
  gui::DisplayRenderer renderer(layout_of(o));
  gui::Mp4Options options;
  options.width = renderer.layout().width;
  options.height = renderer.layout().height;
  options.frames_per_second = o.fps;
  options.codec = o.codec;
  gui::Mp4Writer writer(o.out, options);
  const int frames = static_cast<int>(o.seconds * o.fps + 0.5);
  const double start = snapshot.task_elapsed_s;
  const int torso_input = snapshot.torso.input;
  for (int i = 0; i < frames; ++i) {
    snapshot.task_elapsed_s = start + i / o.fps;
    snapshot.torso.input = (i / 15) % 2 == 0 ? torso_input : 0;
    if (!writer.write(renderer.render(snapshot))) throw std::runtime_error(writer.error());
  }
  writer.close();
  std::printf("wrote %s (%d frames, %dx%d, %.1f s at %.0f fps, %s)\n", o.out.c_str(), frames,
              options.width, options.height, frames / o.fps, o.fps, o.codec.c_str());
}

}  // namespace

void add_display_commands(CLI::App& app) {
  auto* display =
      app.add_subcommand("display", "Operator display: render example states (PNG, JPEG, MP4)");
  display->require_subcommand(1);
  auto options = std::make_shared<DisplayRenderOptions>();
  auto* render = display->add_subcommand("render", "Render an example state to a PNG");
  render->add_option("--state", options->state, "Example state: " + state_list())
      ->capture_default_str();
  render->add_option("--out", options->out, "Output PNG")->capture_default_str();
  render->add_option("--urdf", options->urdf, "Robot model (default: the shipped TIAGo++)");
  render->add_option("--width", options->width, "Frame width (px)")->capture_default_str();
  render->add_option("--height", options->height, "Frame height (px)")->capture_default_str();
  render->add_flag("--headset-eye", options->headset_eye,
                   "Use the per-eye headset layout (1224x1224) instead of --width/--height");
  render->add_option("--jpeg", options->jpeg, "Also write the frame as JPEG (libturbojpeg)");
  render->callback([options] { render_example(*options); });

  auto* video = display->add_subcommand(
      "video", "Render a short MP4 of an example state (ffmpeg; timer running, inputs pulsing)");
  video->add_option("--state", options->state, "Example state: " + state_list())
      ->capture_default_str();
  video->add_option("--out", options->out, "Output MP4")->required();
  video->add_option("--seconds", options->seconds, "Length (s)")
      ->check(CLI::Range(0.1, 600.0))
      ->capture_default_str();
  video->add_option("--fps", options->fps, "Frames per second")
      ->check(CLI::Range(1.0, 120.0))
      ->capture_default_str();
  video->add_option("--codec", options->codec, "ffmpeg video encoder (libx264 or mpeg4)")
      ->capture_default_str();
  video->add_option("--urdf", options->urdf, "Robot model (default: the shipped TIAGo++)");
  video->add_option("--width", options->width, "Frame width (px)")->capture_default_str();
  video->add_option("--height", options->height, "Frame height (px)")->capture_default_str();
  video->add_flag("--headset-eye", options->headset_eye, "Use the per-eye headset layout");
  video->callback([options] { render_video(*options); });

  auto* keys = display->add_subcommand(
      "keys", "Print the desktop operator's key map as a Markdown table (docs/display.md)");
  keys->callback([] {
    std::printf("| keys | action |\n|---|---|\n");
    for (const gui::DesktopKeyHelp& k : gui::desktop_key_help()) {
      std::printf("| %s | %s |\n", k.keys, k.action);
    }
  });
}

}  // namespace bodyfollow::app
