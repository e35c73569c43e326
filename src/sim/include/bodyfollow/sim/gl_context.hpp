#pragma once
// A headless OpenGL context for MuJoCo's offscreen renderer, with no display: EGL surfaceless
// (a pbuffer-capable config, no surface) first, OSMesa (software) as the fallback, picked at
// run time. BODYFOLLOW_GL=egl|osmesa forces one. The context is current on the thread that
// made it; render on that thread.
#include <memory>
#include <string_view>

namespace bodyfollow::sim {

enum class GlBackend { egl, osmesa };

class GlContext {
 public:
  // Throws std::runtime_error saying what each back end reported when neither works.
  [[nodiscard]] static std::unique_ptr<GlContext> create(int width, int height);
  virtual ~GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  [[nodiscard]] virtual GlBackend backend() const = 0;
  virtual void make_current() = 0;

 protected:
  GlContext() = default;
};

[[nodiscard]] std::string_view to_string(GlBackend backend);

}  // namespace bodyfollow::sim
