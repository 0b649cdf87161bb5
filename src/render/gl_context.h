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

// backend: "auto" (EGL, then OSMesa), "egl" or "osmesa". Throws lagea::Error when none works,
// with each backend's reason.
std::unique_ptr<GlContext> create_gl_context(const std::string& backend = "auto");

}  // namespace lagea::render
