#pragma once
// The head RGB camera rendered offscreen by MuJoCo: 640×480, 63° horizontal field of view,
// at head_front_camera_rgb_optical_frame (the generated MJCF's camera "head_front_camera").
#include <memory>
#include <string_view>

#include <mujoco/mujoco.h>

#include "bodyfollow/core/robot_port.hpp"
#include "bodyfollow/sim/gl_context.hpp"

namespace bodyfollow::sim {

class HeadCamera {
 public:
  // Makes the GL context and MuJoCo's render context; throws std::runtime_error on failure.
  explicit HeadCamera(const mjModel& model);
  ~HeadCamera();
  HeadCamera(const HeadCamera&) = delete;
  HeadCamera& operator=(const HeadCamera&) = delete;

  // Renders the current state into `out` (rows top-down; sized once, then reused).
  void render(const mjModel& model, mjData& data, core::RgbImage& out);

  [[nodiscard]] std::string_view backend_name() const { return to_string(gl_->backend()); }

 private:
  std::unique_ptr<GlContext> gl_;
  mjvScene scene_{};
  mjvCamera camera_{};
  mjvOption option_{};
  mjrContext context_{};
  std::unique_ptr<unsigned char[]> flipped_;
  int width_ = 0, height_ = 0;
};

}  // namespace bodyfollow::sim
