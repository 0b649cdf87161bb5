#include "render/renderer.h"

#include <algorithm>
#include <array>
#include <cstring>

#include "core/error.h"

namespace lagea::render {

// MuJoCo visualisation state, private to one renderer.
struct Renderer::Gl {
  sim::ModelPtr model;  // private copy whose off-screen size matches the current request
  mjvScene scene;
  mjvOption option;
  mjrContext context;
  bool context_made = false;
  int width = 0;
  int height = 0;
  std::vector<uint8_t> flipped;  // (height x width x 3) rows bottom-up, as OpenGL returns them
};

Renderer::Renderer(sim::SharedModel model, RenderOptions options)
    : model_(std::move(model)),
      options_(std::move(options)),
      context_(create_gl_context(options_.backend)),
      gl_(std::make_unique<Gl>()) {
  gl_->model.reset(mj_copyModel(nullptr, model_.get()));
  if (!gl_->model) fail("cannot copy the model for rendering");
  mjv_defaultScene(&gl_->scene);
  mjv_makeScene(gl_->model.get(), &gl_->scene, options_.max_geoms);
  mjv_defaultOption(&gl_->option);
  mjr_defaultContext(&gl_->context);
  for (int flag : {mjRND_SHADOW, mjRND_REFLECTION, mjRND_SKYBOX}) {
    gl_->scene.flags[flag] = options_.fancy ? 1 : 0;
  }
}

Renderer::~Renderer() {
  context_->make_current();
  if (gl_->context_made) mjr_freeContext(&gl_->context);
  mjv_freeScene(&gl_->scene);
}

void Renderer::ensure_buffer(int width, int height) {
  if (width < 1 || height < 1 || width > 4096 || height > 4096) {
    fail("render size {}x{} is invalid (expected 1..4096 on each side)", width, height);
  }
  if (gl_->context_made && gl_->width == width && gl_->height == height) return;
  // The off-screen buffer is sized from the model at mjr_makeContext: resize by remaking it.
  if (gl_->context_made) mjr_freeContext(&gl_->context);
  mjModel* m = gl_->model.get();
  m->vis.global.offwidth = width;
  m->vis.global.offheight = height;
  m->vis.quality.offsamples = options_.fancy ? 4 : 0;
  if (!options_.fancy) m->vis.quality.shadowsize = 0;
  mjr_defaultContext(&gl_->context);
  struct Args {
    mjModel* model;
    mjrContext* context;
  } args{m, &gl_->context};
  // mjr_makeContext reports a missing or broken OpenGL through mju_error.
  sim::guard_mujoco(
      "mjr_makeContext",
      [](void* p) {
        auto* a = static_cast<Args*>(p);
        mjr_makeContext(a->model, a->context, mjFONTSCALE_100);
      },
      &args);
  gl_->context_made = true;
  mjr_setBuffer(mjFB_OFFSCREEN, &gl_->context);
  if (gl_->context.currentBuffer != mjFB_OFFSCREEN) fail("OpenGL off-screen buffer unavailable");
  gl_->width = width;
  gl_->height = height;
}

void Renderer::render(const mjData* data, std::string_view camera, int width, int height,
                      Image& out) {
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FIXED;
  cam.fixedcamid = mj_name2id(model_.get(), mjOBJ_CAMERA, std::string(camera).c_str());
  if (cam.fixedcamid < 0) {
    std::string names;
    for (int i = 0; i < model_->ncam; ++i) {
      names += std::string(i ? ", " : "") + (model_->names + model_->name_camadr[i]);
    }
    fail("the scene has no camera named '{}' (cameras: {})", camera,
         names.empty() ? "none" : names);
  }
  // Column 1 of cam_xmat is the camera's up axis in world coordinates.
  const bool upside_down = data->cam_xmat[9 * cam.fixedcamid + 7] < 0;
  render_camera(data, &cam, width, height, out, options_.upright && upside_down);
}

void Renderer::render(const mjData* data, const FreeCamera& camera, int width, int height,
                      Image& out) {
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) cam.lookat[i] = camera.lookat[i];
  cam.distance = camera.distance;
  cam.azimuth = camera.azimuth;
  cam.elevation = camera.elevation;
  render_camera(data, &cam, width, height, out, false);
}

void Renderer::render_camera(const mjData* data, const void* camera, int width, int height,
                             Image& out, bool rotate) {
  context_->make_current();
  ensure_buffer(width, height);
  auto* cam = static_cast<mjvCamera*>(const_cast<void*>(camera));
  // mjv_updateScene reads the state only; its 2.2 signature lacks the const.
  mjv_updateScene(gl_->model.get(), const_cast<mjData*>(data), &gl_->option, nullptr, cam,
                  mjCAT_ALL, &gl_->scene);
  mjrRect viewport = {0, 0, width, height};
  mjr_render(viewport, &gl_->scene, &gl_->context);
  gl_->flipped.resize(static_cast<size_t>(width) * height * 3);
  mjr_readPixels(gl_->flipped.data(), nullptr, viewport, &gl_->context);
  out.width = width;
  out.height = height;
  out.rgb.resize(gl_->flipped.size());
  const size_t row = static_cast<size_t>(width) * 3;
  for (int y = 0; y < height; ++y) {
    std::memcpy(out.rgb.data() + y * row, gl_->flipped.data() + (height - 1 - y) * row, row);
  }
  if (rotate) {
    // 180 degrees: reverse the pixel order, keeping each pixel's RGB order.
    auto* px = reinterpret_cast<std::array<uint8_t, 3>*>(out.rgb.data());
    std::reverse(px, px + static_cast<size_t>(width) * height);
  }
}

}  // namespace lagea::render
