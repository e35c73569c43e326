#include "bodyfollow/sim/gl_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace bodyfollow::sim {
namespace {

// The GL libraries are opened at run time, not linked: MuJoCo's GL loader resolves GL entry
// points through whichever of EGL / OSMesa is visible in the process, so only the chosen one
// may be global. A failed EGL probe therefore stays local and is closed again.
class Library {
 public:
  Library(const char* name, int mode) : handle_(dlopen(name, mode)) {
    if (handle_ == nullptr) throw std::runtime_error(std::string("cannot open ") + name);
  }
  ~Library() {
    if (handle_ != nullptr && !keep_) dlclose(handle_);
  }
  Library(const Library&) = delete;
  Library& operator=(const Library&) = delete;
  template <class F>
  F symbol(const char* name) const {
    void* address = dlsym(handle_, name);
    if (address == nullptr) throw std::runtime_error(std::string("missing symbol ") + name);
    F function = nullptr;
    static_assert(sizeof function == sizeof address);
    std::memcpy(&function, &address, sizeof function);
    return function;
  }
  // Keeps the library loaded and makes its symbols global (for MuJoCo's loader).
  void make_global(const char* name) {
    keep_ = true;
    if (dlopen(name, RTLD_NOW | RTLD_NOLOAD | RTLD_GLOBAL) == nullptr) {
      throw std::runtime_error(std::string("cannot make ") + name + " global");
    }
  }

 private:
  void* handle_;
  bool keep_ = false;
};

constexpr const char* kEglLibrary = "libEGL.so.1";
constexpr const char* kOsMesaLibrary = "libOSMesa.so.8";

class EglContext final : public GlContext {
 public:
  EglContext() : lib_(kEglLibrary, RTLD_NOW | RTLD_LOCAL) {
    eglGetProcAddress_ = lib_.symbol<PFNEGLGETPROCADDRESSPROC>("eglGetProcAddress");
    eglGetError_ = lib_.symbol<PFNEGLGETERRORPROC>("eglGetError");
    eglGetDisplay_ = lib_.symbol<PFNEGLGETDISPLAYPROC>("eglGetDisplay");
    eglInitialize_ = lib_.symbol<PFNEGLINITIALIZEPROC>("eglInitialize");
    eglTerminate_ = lib_.symbol<PFNEGLTERMINATEPROC>("eglTerminate");
    eglChooseConfig_ = lib_.symbol<PFNEGLCHOOSECONFIGPROC>("eglChooseConfig");
    eglBindAPI_ = lib_.symbol<PFNEGLBINDAPIPROC>("eglBindAPI");
    eglCreateContext_ = lib_.symbol<PFNEGLCREATECONTEXTPROC>("eglCreateContext");
    eglDestroyContext_ = lib_.symbol<PFNEGLDESTROYCONTEXTPROC>("eglDestroyContext");
    eglMakeCurrent_ = lib_.symbol<PFNEGLMAKECURRENTPROC>("eglMakeCurrent");
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress_("eglGetPlatformDisplayEXT"));
    if (get_platform_display != nullptr) {
      display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    }
    if (display_ == EGL_NO_DISPLAY) display_ = eglGetDisplay_(EGL_DEFAULT_DISPLAY);
    if (display_ == EGL_NO_DISPLAY) throw std::runtime_error("EGL: no display");
    EGLint major = 0, minor = 0;
    if (eglInitialize_(display_, &major, &minor) != EGL_TRUE) {
      throw std::runtime_error("EGL: eglInitialize failed (error 0x" + hex(eglGetError_()) + ")");
    }
    const EGLint attributes[] = {EGL_SURFACE_TYPE,
                                 EGL_PBUFFER_BIT,
                                 EGL_RENDERABLE_TYPE,
                                 EGL_OPENGL_BIT,
                                 EGL_RED_SIZE,
                                 8,
                                 EGL_GREEN_SIZE,
                                 8,
                                 EGL_BLUE_SIZE,
                                 8,
                                 EGL_ALPHA_SIZE,
                                 8,
                                 EGL_DEPTH_SIZE,
                                 24,
                                 EGL_STENCIL_SIZE,
                                 8,
                                 EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (eglChooseConfig_(display_, attributes, &config, 1, &count) != EGL_TRUE || count < 1) {
      eglTerminate_(display_);
      throw std::runtime_error("EGL: no RGBA8/depth24 OpenGL config with EGL_PBUFFER_BIT");
    }
    if (eglBindAPI_(EGL_OPENGL_API) != EGL_TRUE) {
      eglTerminate_(display_);
      throw std::runtime_error("EGL: desktop OpenGL API unavailable");
    }
    context_ = eglCreateContext_(display_, config, EGL_NO_CONTEXT, nullptr);
    if (context_ == EGL_NO_CONTEXT) {
      eglTerminate_(display_);
      throw std::runtime_error("EGL: eglCreateContext failed (error 0x" + hex(eglGetError_()) +
                               ")");
    }
    make_current();
    lib_.make_global(kEglLibrary);
  }
  ~EglContext() override {
    eglMakeCurrent_(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext_(display_, context_);
    eglTerminate_(display_);
  }
  [[nodiscard]] GlBackend backend() const override { return GlBackend::egl; }
  void make_current() override {
    if (eglMakeCurrent_(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) != EGL_TRUE) {
      throw std::runtime_error("EGL: eglMakeCurrent without a surface failed (error 0x" +
                               hex(eglGetError_()) + ")");
    }
  }

 private:
  Library lib_;
  PFNEGLGETPROCADDRESSPROC eglGetProcAddress_ = nullptr;
  PFNEGLGETERRORPROC eglGetError_ = nullptr;
  PFNEGLGETDISPLAYPROC eglGetDisplay_ = nullptr;
  PFNEGLINITIALIZEPROC eglInitialize_ = nullptr;
  PFNEGLTERMINATEPROC eglTerminate_ = nullptr;
  PFNEGLCHOOSECONFIGPROC eglChooseConfig_ = nullptr;
  PFNEGLBINDAPIPROC eglBindAPI_ = nullptr;
  PFNEGLCREATECONTEXTPROC eglCreateContext_ = nullptr;
  PFNEGLDESTROYCONTEXTPROC eglDestroyContext_ = nullptr;
  PFNEGLMAKECURRENTPROC eglMakeCurrent_ = nullptr;
  static std::string hex(EGLint code) {
    char buffer[16];
    std::snprintf(buffer, sizeof buffer, "%x", static_cast<unsigned>(code));
    return buffer;
  }
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext(int width, int height)
      : lib_(kOsMesaLibrary, RTLD_NOW | RTLD_GLOBAL),
        width_(width),
        height_(height),
        buffer_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4) {
    using Create = OSMesaContext (*)(GLenum, GLint, GLint, GLint, OSMesaContext);
    create_ = lib_.symbol<Create>("OSMesaCreateContextExt");
    make_current_ = lib_.symbol<MakeCurrent>("OSMesaMakeCurrent");
    destroy_ = lib_.symbol<Destroy>("OSMesaDestroyContext");
    context_ = create_(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (context_ == nullptr) throw std::runtime_error("OSMesa: OSMesaCreateContextExt failed");
    make_current();
    lib_.make_global(kOsMesaLibrary);
  }
  ~OsMesaContext() override { destroy_(context_); }
  [[nodiscard]] GlBackend backend() const override { return GlBackend::osmesa; }
  void make_current() override {
    if (make_current_(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_) == 0) {
      throw std::runtime_error("OSMesa: OSMesaMakeCurrent failed");
    }
  }

 private:
  using MakeCurrent = GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
  using Destroy = void (*)(OSMesaContext);
  Library lib_;
  OSMesaContext (*create_)(GLenum, GLint, GLint, GLint, OSMesaContext) = nullptr;
  MakeCurrent make_current_ = nullptr;
  Destroy destroy_ = nullptr;
  OSMesaContext context_ = nullptr;
  int width_, height_;
  std::vector<unsigned char> buffer_;
};

}  // namespace

std::unique_ptr<GlContext> GlContext::create(int width, int height) {
  const char* forced = std::getenv("BODYFOLLOW_GL");
  const std::string choice = forced != nullptr ? forced : "";
  if (!choice.empty() && choice != "egl" && choice != "osmesa") {
    throw std::runtime_error("BODYFOLLOW_GL must be 'egl' or 'osmesa', not '" + choice + "'");
  }
  std::string egl_error = "not tried (BODYFOLLOW_GL=osmesa)";
  if (choice != "osmesa") {
    try {
      return std::make_unique<EglContext>();
    } catch (const std::exception& e) {
      egl_error = e.what();
    }
  }
  std::string osmesa_error = "not tried (BODYFOLLOW_GL=egl)";
  if (choice != "egl") {
    try {
      return std::make_unique<OsMesaContext>(width, height);
    } catch (const std::exception& e) {
      osmesa_error = e.what();
    }
  }
  throw std::runtime_error("no headless OpenGL context: EGL surfaceless: " + egl_error +
                           "; OSMesa: " + osmesa_error +
                           " (install libegl-mesa0 or libosmesa6, see docs/simulation.md)");
}

std::string_view to_string(GlBackend backend) {
  return backend == GlBackend::egl ? "egl" : "osmesa";
}

}  // namespace bodyfollow::sim
