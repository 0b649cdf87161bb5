#include "render/gl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstdlib>
#include <mutex>
#include <vector>

#include "core/error.h"

namespace lagea::render {
namespace {

thread_local const GlContext* current_context = nullptr;

// MuJoCo loads OpenGL functions once per process through whichever *GetProcAddress symbol is
// globally visible, so the GL library is opened locally to probe it and made global only when it
// works; after that the process is committed to that backend.
std::mutex backend_mutex;
std::string process_backend;

void* open_local(const char* library) { return dlopen(library, RTLD_NOW | RTLD_LOCAL); }

void make_global(const char* library) {
  if (!dlopen(library, RTLD_NOW | RTLD_GLOBAL | RTLD_NOLOAD)) {
    fail("cannot promote {} to global symbols: {}", library, dlerror());
  }
}

template <typename Fn>
Fn symbol(void* library, const char* name) {
  auto* fn = reinterpret_cast<Fn>(dlsym(library, name));
  if (!fn) fail("{} is missing from the GL library", name);
  return fn;
}

constexpr const char* kEglLibrary = "libEGL.so.1";
constexpr const char* kOsMesaLibrary = "libOSMesa.so.8";

// The EGL entry points used here, resolved from a locally opened libEGL.
struct EglApi {
  PFNEGLGETPROCADDRESSPROC get_proc_address;
  PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display;
  PFNEGLINITIALIZEPROC initialize;
  PFNEGLCHOOSECONFIGPROC choose_config;
  PFNEGLBINDAPIPROC bind_api;
  PFNEGLCREATECONTEXTPROC create_context;
  PFNEGLDESTROYCONTEXTPROC destroy_context;
  PFNEGLMAKECURRENTPROC make_current;
  PFNEGLGETERRORPROC get_error;
  PFNEGLTERMINATEPROC terminate;

  static const EglApi& get() {
    static const EglApi api = [] {
      void* lib = open_local(kEglLibrary);
      if (!lib) fail("cannot open {}: {}", kEglLibrary, dlerror());
      EglApi a{};
      a.get_proc_address = symbol<PFNEGLGETPROCADDRESSPROC>(lib, "eglGetProcAddress");
      a.get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
          a.get_proc_address("eglGetPlatformDisplayEXT"));
      if (!a.get_platform_display) fail("EGL has no eglGetPlatformDisplayEXT");
      a.initialize = symbol<PFNEGLINITIALIZEPROC>(lib, "eglInitialize");
      a.choose_config = symbol<PFNEGLCHOOSECONFIGPROC>(lib, "eglChooseConfig");
      a.bind_api = symbol<PFNEGLBINDAPIPROC>(lib, "eglBindAPI");
      a.create_context = symbol<PFNEGLCREATECONTEXTPROC>(lib, "eglCreateContext");
      a.destroy_context = symbol<PFNEGLDESTROYCONTEXTPROC>(lib, "eglDestroyContext");
      a.make_current = symbol<PFNEGLMAKECURRENTPROC>(lib, "eglMakeCurrent");
      a.get_error = symbol<PFNEGLGETERRORPROC>(lib, "eglGetError");
      a.terminate = symbol<PFNEGLTERMINATEPROC>(lib, "eglTerminate");
      return a;
    }();
    return api;
  }
};

struct OsMesaApi {
  decltype(&OSMesaCreateContextExt) create_context_ext;
  decltype(&OSMesaMakeCurrent) make_current;
  decltype(&OSMesaDestroyContext) destroy_context;

  static const OsMesaApi& get() {
    static const OsMesaApi api = [] {
      void* lib = open_local(kOsMesaLibrary);
      if (!lib) fail("cannot open {}: {}", kOsMesaLibrary, dlerror());
      return OsMesaApi{symbol<decltype(&OSMesaCreateContextExt)>(lib, "OSMesaCreateContextExt"),
                       symbol<decltype(&OSMesaMakeCurrent)>(lib, "OSMesaMakeCurrent"),
                       symbol<decltype(&OSMesaDestroyContext)>(lib, "OSMesaDestroyContext")};
    }();
    return api;
  }
};

class EglContext final : public GlContext {
 public:
  EglContext() {
    const EglApi& egl = EglApi::get();
    display_ =
        egl.get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY) fail("EGL surfaceless display unavailable");
    EGLint major = 0, minor = 0;
    if (!egl.initialize(display_, &major, &minor)) {
      fail("eglInitialize failed (error 0x{:x})", egl.get_error());
    }
    const EGLint config_attribs[] = {EGL_RED_SIZE,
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
                                     EGL_RENDERABLE_TYPE,
                                     EGL_OPENGL_BIT,
                                     EGL_SURFACE_TYPE,
                                     EGL_PBUFFER_BIT,
                                     EGL_NONE};
    EGLConfig config;
    EGLint count = 0;
    if (!egl.choose_config(display_, config_attribs, &config, 1, &count) || count < 1) {
      egl.terminate(display_);
      fail("EGL has no RGBA8/depth24 OpenGL config");
    }
    if (!egl.bind_api(EGL_OPENGL_API)) fail("EGL cannot bind the desktop OpenGL API");
    context_ = egl.create_context(display_, config, EGL_NO_CONTEXT, nullptr);
    if (context_ == EGL_NO_CONTEXT) fail("eglCreateContext failed (error 0x{:x})", egl.get_error());
    make_current();
  }
  ~EglContext() override {
    const EglApi& egl = EglApi::get();
    if (current_context == this) {
      egl.make_current(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      current_context = nullptr;
    }
    egl.destroy_context(display_, context_);
    // The display is shared process-wide by EGL: terminating it would break other contexts.
  }
  void make_current() override {
    if (current_context == this) return;
    const EglApi& egl = EglApi::get();
    if (!egl.make_current(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      fail("eglMakeCurrent failed (error 0x{:x})", egl.get_error());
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
    context_ = OsMesaApi::get().create_context_ext(OSMESA_RGBA, 24, 8, 8, nullptr);
    if (!context_) fail("OSMesaCreateContextExt failed");
    make_current();
  }
  ~OsMesaContext() override {
    if (current_context == this) current_context = nullptr;
    OsMesaApi::get().destroy_context(context_);
  }
  void make_current() override {
    if (current_context == this) return;
    // MuJoCo renders into its own off-screen framebuffer; this buffer only backs the window.
    if (!OsMesaApi::get().make_current(context_, buffer_.data(), GL_UNSIGNED_BYTE, kSize, kSize)) {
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
  std::lock_guard<std::mutex> lock(backend_mutex);
  if (!process_backend.empty()) {
    if (backend != "auto" && backend != process_backend) {
      fail(
          "GL backend '{}' requested, but this process already renders with '{}' (MuJoCo "
          "binds one OpenGL library per process)",
          backend, process_backend);
    }
    if (process_backend == "egl") return std::make_unique<EglContext>();
    return std::make_unique<OsMesaContext>();
  }
  std::string reasons;
  if (backend == "auto" || backend == "egl") {
    try {
      auto context = std::make_unique<EglContext>();
      make_global(kEglLibrary);
      process_backend = "egl";
      return context;
    } catch (const Error& e) {
      reasons += std::string("EGL: ") + e.what();
    }
  }
  if (backend == "auto" || backend == "osmesa") {
    try {
      auto context = std::make_unique<OsMesaContext>();
      make_global(kOsMesaLibrary);
      process_backend = "osmesa";
      return context;
    } catch (const Error& e) {
      reasons += std::string(reasons.empty() ? "" : "; ") + "OSMesa: " + e.what();
    }
  }
  fail("no headless OpenGL context could be created ({})", reasons);
}

void rasterize_on_calling_thread() { setenv("LP_NUM_THREADS", "0", /*overwrite=*/0); }

}  // namespace lagea::render
