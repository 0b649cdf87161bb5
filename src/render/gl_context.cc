#include "render/gl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>

#include <vector>

#include "core/error.h"

namespace lagea::render {
namespace {

thread_local const GlContext* current_context = nullptr;

class EglContext final : public GlContext {
 public:
  EglContext() {
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_platform_display) fail("EGL has no eglGetPlatformDisplayEXT");
    display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY) fail("EGL surfaceless display unavailable");
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display_, &major, &minor)) {
      fail("eglInitialize failed (error 0x{:x})", eglGetError());
    }
    const EGLint config_attribs[] = {EGL_RED_SIZE,   8, EGL_GREEN_SIZE,      8,
                                     EGL_BLUE_SIZE,  8, EGL_ALPHA_SIZE,      8,
                                     EGL_DEPTH_SIZE, 24, EGL_STENCIL_SIZE,   8,
                                     EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                     EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
    EGLConfig config;
    EGLint count = 0;
    if (!eglChooseConfig(display_, config_attribs, &config, 1, &count) || count < 1) {
      eglTerminate(display_);
      fail("EGL has no RGBA8/depth24 OpenGL config");
    }
    if (!eglBindAPI(EGL_OPENGL_API)) fail("EGL cannot bind the desktop OpenGL API");
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, nullptr);
    if (context_ == EGL_NO_CONTEXT) fail("eglCreateContext failed (error 0x{:x})", eglGetError());
    make_current();
  }
  ~EglContext() override {
    if (current_context == this) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      current_context = nullptr;
    }
    eglDestroyContext(display_, context_);
    // The display is shared process-wide by EGL: terminating it would break other contexts.
  }
  void make_current() override {
    if (current_context == this) return;
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      fail("eglMakeCurrent failed (error 0x{:x})", eglGetError());
    }
    current_context = this;
  }
  const char* backend() const override { return "egl"; }

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext() : buffer_(kSize * kSize * 4) {
    context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, nullptr);
    if (!context_) fail("OSMesaCreateContextExt failed");
    make_current();
  }
  ~OsMesaContext() override {
    if (current_context == this) current_context = nullptr;
    OSMesaDestroyContext(context_);
  }
  void make_current() override {
    if (current_context == this) return;
    // MuJoCo renders into its own off-screen framebuffer; this buffer only backs the window.
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, kSize, kSize)) {
      fail("OSMesaMakeCurrent failed");
    }
    current_context = this;
  }
  const char* backend() const override { return "osmesa"; }

 private:
  static constexpr int kSize = 64;
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> buffer_;
};

}  // namespace

std::unique_ptr<GlContext> create_gl_context(const std::string& backend) {
  if (backend != "auto" && backend != "egl" && backend != "osmesa") {
    fail("unknown GL backend '{}' (expected auto|egl|osmesa)", backend);
  }
  std::string reasons;
  if (backend == "auto" || backend == "egl") {
    try {
      return std::make_unique<EglContext>();
    } catch (const Error& e) {
      reasons += std::string("EGL: ") + e.what();
    }
  }
  if (backend == "auto" || backend == "osmesa") {
    try {
      return std::make_unique<OsMesaContext>();
    } catch (const Error& e) {
      reasons += std::string(reasons.empty() ? "" : "; ") + "OSMesa: " + e.what();
    }
  }
  fail("no headless OpenGL context could be created ({})", reasons);
}

}  // namespace lagea::render
