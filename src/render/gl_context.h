// Headless OpenGL contexts: EGL on Mesa's surfaceless platform, OSMesa as the fallback. The
// backend is chosen at run time; no environment variables are needed.
#pragma once

#include <memory>
#include <string>

namespace lagea::render {

class GlContext {
 public:
  virtual ~GlContext() = default;
  // Makes this context current on the calling thread (cheap when it already is).
  virtual void make_current() = 0;
  virtual const char* backend() const = 0;
};

// Mesa's software rasterizer (llvmpipe) hands tiles to one thread per core by default; for
// 84-px frames that costs more than it saves (fit-encoder's reach episodes: 28 s of rendering
// with its threads, 16 s on the calling thread, the same pixels) and the threads compete with
// the learner for the cores. Sets LP_NUM_THREADS=0 (rasterize on the calling thread) unless the
// user set it. Mesa reads it when the first context is made: call it first thing in main(),
// before any thread starts (setenv is not thread-safe).
void rasterize_on_calling_thread();

// backend: "auto" (EGL, then OSMesa), "egl" or "osmesa". Throws lagea::Error when none works,
// with each backend's reason.
std::unique_ptr<GlContext> create_gl_context(const std::string& backend = "auto");

}  // namespace lagea::render
