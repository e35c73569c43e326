// JPEG, PNG and MP4 outputs of rendered frames.
#include <cairo.h>
#include <gtest/gtest.h>
#include <turbojpeg.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "bodyfollow/gui/display_renderer.hpp"
#include "bodyfollow/gui/example_states.hpp"
#include "bodyfollow/gui/jpeg_encoder.hpp"
#include "bodyfollow/gui/mp4_writer.hpp"
#include "bodyfollow/gui/png_writer.hpp"
#include "display_fixture.hpp"

namespace bodyfollow::gui {
namespace {

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("bodyfollow_gui_" + std::to_string(::getpid()) + "_" + name);
}

TEST(JpegEncoder, EncodesTheFrameItDecodesBackTo) {
  DisplayRenderer renderer;
  const FrameView frame =
      renderer.render(example_snapshot(ExampleState::elbow_alert, testing::marker_kinematics()));
  JpegEncoder encoder(frame.width, frame.height, 90);
  const auto jpeg = encoder.encode(frame);
  ASSERT_FALSE(jpeg.empty()) << encoder.error();
  EXPECT_EQ(jpeg[0], 0xFF);  // SOI marker
  EXPECT_EQ(jpeg[1], 0xD8);

  tjhandle decoder = tjInitDecompress();
  int w = 0, h = 0, subsampling = 0, colourspace = 0;
  ASSERT_EQ(tjDecompressHeader3(decoder, jpeg.data(), static_cast<unsigned long>(jpeg.size()), &w,
                                &h, &subsampling, &colourspace),
            0);
  EXPECT_EQ(w, frame.width);
  EXPECT_EQ(h, frame.height);
  std::vector<unsigned char> rgb(static_cast<std::size_t>(w) * h * 3);
  ASSERT_EQ(tjDecompress2(decoder, jpeg.data(), static_cast<unsigned long>(jpeg.size()), rgb.data(),
                          w, 0, h, TJPF_RGB, 0),
            0);
  tjDestroy(decoder);
  double error = 0.0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const unsigned char* p = &rgb[(static_cast<std::size_t>(y) * w + x) * 3];
      error += std::abs(p[0] - frame.red(x, y)) + std::abs(p[1] - frame.green(x, y)) +
               std::abs(p[2] - frame.blue(x, y));
    }
  }
  EXPECT_LT(error / (3.0 * w * h), 4.0);  // mean absolute error per channel, of 255
}

TEST(JpegEncoder, RejectsAFrameOfAnotherSize) {
  DisplayRenderer renderer;
  const FrameView frame =
      renderer.render(example_snapshot(ExampleState::elbow_alert, testing::marker_kinematics()));
  JpegEncoder encoder(640, 480);
  EXPECT_TRUE(encoder.encode(frame).empty());
  EXPECT_NE(std::string(encoder.error()), "");
}

TEST(PngWriter, WritesAFrameCairoReadsBack) {
  DisplayLayout layout;
  layout.width = 400;
  layout.height = 300;
  DisplayRenderer renderer(layout);
  const FrameView frame = renderer.render(
      example_snapshot(ExampleState::baseline_touchpad, testing::marker_kinematics()));
  const auto path = temp_file("frame.png");
  write_png(frame, path);
  cairo_surface_t* back = cairo_image_surface_create_from_png(path.c_str());
  ASSERT_EQ(cairo_surface_status(back), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(cairo_image_surface_get_width(back), 400);
  EXPECT_EQ(cairo_image_surface_get_height(back), 300);
  cairo_surface_destroy(back);
  std::filesystem::remove(path);
  EXPECT_THROW(write_png(frame, "/nonexistent-folder/x.png"), std::runtime_error);
}

TEST(Mp4Writer, MissingFfmpegIsAClearError) {
  Mp4Options options;
  options.ffmpeg = "ffmpeg-that-is-not-installed";
  try {
    Mp4Writer writer(temp_file("never.mp4"), options);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("install ffmpeg"), std::string::npos) << e.what();
  }
}

// Runs ffprobe and returns its one-line answer (empty on failure).
std::string probe(const std::filesystem::path& file, const std::string& entries) {
  const std::string command = "ffprobe -v error -select_streams v:0 -show_entries " + entries +
                              " -of csv=p=0 '" + file.string() + "'";
  std::FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return {};
  char line[256] = {};
  const bool ok = std::fgets(line, sizeof line, pipe) != nullptr;
  ::pclose(pipe);
  std::string out = ok ? line : "";
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

TEST(Mp4Writer, WritesAVideoFfprobeReadsWithTheRightSizeAndLength) {
  if (find_program("ffmpeg").empty() || find_program("ffprobe").empty()) {
    GTEST_SKIP() << "ffmpeg/ffprobe not installed";
  }
  DisplayLayout layout;
  layout.width = 320;
  layout.height = 180;
  DisplayRenderer renderer(layout);
  DisplaySnapshot s =
      example_snapshot(ExampleState::coupled_boundary, testing::marker_kinematics());
  Mp4Options options;
  options.width = 320;
  options.height = 180;
  options.frames_per_second = 10.0;
  const auto path = temp_file("clip.mp4");
  Mp4Writer writer(path, options);
  for (int i = 0; i < 20; ++i) {
    s.task_elapsed_s = i * 0.1;
    ASSERT_TRUE(writer.write(renderer.render(s))) << writer.error();
  }
  writer.close();
  EXPECT_EQ(writer.frames_written(), 20);
  // One ffprobe call: width, height, frame count, duration.
  const std::string answer = probe(path, "stream=width,height,nb_frames,duration");
  EXPECT_EQ(answer.substr(0, answer.rfind(',')), "320,180,2.000000") << answer;
  EXPECT_EQ(answer.substr(answer.rfind(',') + 1), "20") << answer;
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace bodyfollow::gui
