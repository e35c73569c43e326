#include "bodyfollow/sim/head_camera.hpp"

#include <cstring>
#include <stdexcept>
#include <string>

#include "bodyfollow/sim/mujoco_model.hpp"
#include "bodyfollow/sim/robot_mjcf.hpp"

namespace bodyfollow::sim {

HeadCamera::HeadCamera(const mjModel& model)
    : gl_(GlContext::create(kHeadCameraWidth, kHeadCameraHeight)),
      width_(kHeadCameraWidth),
      height_(kHeadCameraHeight) {
  if (model.vis.global.offwidth < width_ || model.vis.global.offheight < height_) {
    throw std::runtime_error(
        "the model's offscreen buffer (<visual><global offwidth/offheight>) "
        "is smaller than 640x480");
  }
  camera_.type = mjCAMERA_FIXED;
  camera_.fixedcamid = require_id(model, mjOBJ_CAMERA, kHeadCameraName);
  mjv_defaultOption(&option_);
  option_.flags[mjVIS_TENDON] = 0;  // cloth internals: the skin shows the cloth
  mjv_defaultScene(&scene_);
  mjv_makeScene(&model, &scene_, 4000);
  // Software GL (llvmpipe, the headless case) spends most of a frame on the shadow pass.
  scene_.flags[mjRND_SHADOW] = 0;
  mjr_defaultContext(&context_);
  mjr_makeContext(&model, &context_, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN) {
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
    throw std::runtime_error("MuJoCo could not make its offscreen framebuffer on " +
                             std::string(backend_name()));
  }
  flipped_ = std::make_unique<unsigned char[]>(static_cast<std::size_t>(width_) * 3);
}

HeadCamera::~HeadCamera() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

void HeadCamera::render(const mjModel& model, mjData& data, core::RgbImage& out) {
  const auto row_bytes = static_cast<std::size_t>(width_) * 3;
  out.width = width_;
  out.height = height_;
  out.stamp = data.time;
  out.rgb.resize(row_bytes * static_cast<std::size_t>(height_));
  gl_->make_current();
  mjv_updateScene(&model, &data, &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  const mjrRect viewport{0, 0, width_, height_};
  mjr_render(viewport, &scene_, &context_);
  mjr_readPixels(out.rgb.data(), nullptr, viewport, &context_);
  // OpenGL's rows run bottom-up; images run top-down.
  for (int top = 0, bottom = height_ - 1; top < bottom; ++top, --bottom) {
    unsigned char* a = out.rgb.data() + static_cast<std::size_t>(top) * row_bytes;
    unsigned char* b = out.rgb.data() + static_cast<std::size_t>(bottom) * row_bytes;
    std::memcpy(flipped_.get(), a, row_bytes);
    std::memcpy(a, b, row_bytes);
    std::memcpy(b, flipped_.get(), row_bytes);
  }
}

}  // namespace bodyfollow::sim
