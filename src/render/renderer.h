// Off-screen rendering of a simulation from a named camera or a free camera, to RGB buffers.
// One Renderer per thread: each owns its GL context, scene and off-screen buffer.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <string_view>

#include "render/gl_context.h"
#include "render/image.h"
#include "sim/model.h"

namespace lagea::render {

struct RenderOptions {
  // Shadows, reflections and 4x multisampling: pretty but 10x slower on a CPU rasteriser.
  bool fancy = false;
  // "auto" tries EGL (Mesa surfaceless) first, then OSMesa.
  std::string backend = "auto";
  // Rotate a fixed camera's image by 180 degrees when the camera's up axis points down (as
  // Meta-World's corner and corner2 poses do), so every picture is right side up.
  bool upright = true;
  // Geoms the scene can hold; MT10 scenes use a few hundred.
  int max_geoms = 2000;
};

// A free camera given by pose, as in MuJoCo's mjvCamera.
struct FreeCamera {
  std::array<double, 3> lookat = {0, 0.6, 0.1};
  double distance = 1.5;
  double azimuth = 90;     // degrees
  double elevation = -30;  // degrees
};

class Renderer {
 public:
  explicit Renderer(sim::SharedModel model, RenderOptions options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Renders the state in `data` (after mj_forward/mj_step). Throws lagea::Error for an unknown
  // camera or a size outside 1..4096.
  void render(const mjData* data, std::string_view camera, int width, int height, Image& out);
  void render(const mjData* data, const FreeCamera& camera, int width, int height, Image& out);
  Image render(const mjData* data, std::string_view camera, int width, int height) {
    Image image;
    render(data, camera, width, height, image);
    return image;
  }

  const char* backend() const { return context_->backend(); }

 private:
  struct Gl;
  void render_camera(const mjData* data, const void* camera, int width, int height, Image& out,
                     bool rotate);
  void ensure_buffer(int width, int height);

  sim::SharedModel model_;
  RenderOptions options_;
  std::unique_ptr<GlContext> context_;
  std::unique_ptr<Gl> gl_;
};

}  // namespace lagea::render
