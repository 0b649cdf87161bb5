#include <fmt/format.h>

#include <iostream>

#include "cli/command.h"
#include "cli/env_options.h"
#include "cli/parse.h"
#include "core/error.h"
#include "render/renderer.h"
#include "sim/physics.h"

namespace lagea::cli {
namespace {

// The reset frame of a task, rendered as training frames are (Environment::render).
nlohmann::json render_task(const env::EnvConfig& config, const std::string& camera, int width,
                           int height, const std::string& out) {
  env::Environment environment(config);
  environment.reset(static_cast<uint64_t>(config.seed));
  const std::string& name = camera.empty() ? environment.default_camera() : camera;
  render::write_png(environment.render(name, width, height), out);
  std::cout << fmt::format("wrote {} ({}x{}, {} seed {}, camera {})\n", out, width, height,
                           environment.task().name, config.seed, name);
  return {{"out", out},
          {"width", width},
          {"height", height},
          {"camera", name},
          {"task", environment.task().name},
          {"seed", config.seed}};
}

std::string first_camera(const sim::Physics& physics) {
  const mjModel* m = physics.model();
  if (m->ncam == 0) fail("the scene has no camera to render from");
  const char* name = mj_id2name(m, mjOBJ_CAMERA, 0);
  if (!name) fail("the scene's first camera has no name: give --camera");
  return name;
}

}  // namespace

Command render_command() {
  return {"render", "render one frame of a scene from a named camera to a PNG", [](CLI::App& sub) {
            struct Options {
              std::string scene;
              std::string camera;  // "": the family's default (--task), the first (--scene)
              std::string size = "128x128";
              std::string out = "frame.png";
              bool fancy = false;
              env::EnvConfig env{.task = ""};
            };
            auto o = std::make_shared<Options>();
            sub.add_option("--scene", o->scene, "MJCF scene file (or use --task)");
            add_env_options(sub, o->env, /*task_required=*/false);
            add_camera_option(sub, o->camera,
                              "camera name; with --scene: the scene's first camera");
            sub.add_option("--size", o->size, "image size WxH")->capture_default_str();
            sub.add_option("--out", o->out, "PNG file to write")->capture_default_str();
            sub.add_flag("--fancy", o->fancy, "shadows, reflections and multisampling");
            return [o]() -> nlohmann::json {
              auto [width, height] = parse_size(o->size);
              if (o->scene.empty() == o->env.task.empty()) {
                fail("give exactly one of --scene FILE.xml or --task NAME");
              }
              if (!o->env.task.empty())
                return render_task(o->env, o->camera, width, height, o->out);
              auto physics = sim::Physics::from_file(o->scene);
              if (o->camera.empty()) o->camera = first_camera(physics);
              render::Renderer renderer(physics.shared_model(), {.fancy = o->fancy});
              auto image = renderer.render(physics.data(), o->camera, width, height);
              render::write_png(image, o->out);
              std::cout << fmt::format("wrote {} ({}x{}, camera {}, {} backend)\n", o->out, width,
                                       height, o->camera, renderer.backend());
              return {{"out", o->out},
                      {"width", width},
                      {"height", height},
                      {"camera", o->camera},
                      {"backend", renderer.backend()}};
            };
          }};
}

}  // namespace lagea::cli
