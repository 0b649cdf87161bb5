#include <fmt/format.h>

#include <iostream>

#include "cli/command.h"
#include "cli/env_options.h"
#include "cli/parse.h"
#include "env/goal_image.h"
#include "tasks/registry.h"

namespace lagea::cli {
namespace {

// The camera a goal image of `task` is rendered from: the requested one, else its family's.
std::string camera_for(const std::string& task, const std::string& requested) {
  return requested.empty() ? tasks::resolve_task_name(task).family->default_camera : requested;
}

std::string described(const env::GoalImage& goal) {
  if (goal.step == 0) return "posed: the expert did not succeed, the object is put at the goal";
  return fmt::format("first success at step {}", goal.step);
}

// `--task all`: one row per variant (fixed with --seed, random with --seed + 1), one column per
// registered task of every family (or of one: --task fetch), in registry order.
template <typename Options>
nlohmann::json contact_sheet(const Options& o, int width, int height) {
  std::vector<render::Image> images;
  nlohmann::json steps = nlohmann::json::array();
  const auto names = tasks::tasks_named(o.env.task);
  for (const char* variant : {"fixed", "random"}) {
    for (const auto& name : names) {
      env::EnvConfig config = o.env;
      config.task = name;
      config.variant = variant;
      config.seed = o.env.seed + (variant == std::string("random"));
      const auto goal = env::goal_image(config, o.camera, width, height);
      images.push_back(goal.image);
      steps.push_back({{"task", name},
                       {"variant", variant},
                       {"seed", config.seed},
                       {"camera", camera_for(name, o.camera)},
                       {"step", goal.step}});
      std::cerr << fmt::format("{} {} seed {}: {}\n", name, variant, config.seed, described(goal));
    }
  }
  render::write_png(env::tile(images, static_cast<int>(names.size())), o.out);
  std::cout << fmt::format("wrote {} ({} goal images)\n", o.out, images.size());
  return {{"out", o.out}, {"images", steps}};
}

}  // namespace

Command goal_image_command() {
  return {"goal-image", "render the expert's first success frame for a task, variant and seed",
          [](CLI::App& sub) {
            struct Options {
              env::EnvConfig env;
              std::string camera;  // "": the family's default
              std::string size = "128x128";
              std::string out = "goal.png";
            };
            auto o = std::make_shared<Options>();
            add_env_options(sub,
                            o->env);  // --task all|FAMILY: contact sheet of every task and variant
            add_camera_option(sub, o->camera, "camera name");
            sub.add_option("--size", o->size, "image size WxH")->capture_default_str();
            sub.add_option("--out", o->out, "PNG file to write")->capture_default_str();
            return [o]() -> nlohmann::json {
              auto [width, height] = parse_size(o->size);
              if (o->env.task == "all" || tasks::find_family(o->env.task)) {
                return contact_sheet(*o, width, height);
              }
              const auto goal = env::goal_image(o->env, o->camera, width, height);
              render::write_png(goal.image, o->out);
              std::cout << fmt::format("wrote {} ({})\n", o->out, described(goal));
              return {{"out", o->out},
                      {"task", o->env.task},
                      {"seed", o->env.seed},
                      {"camera", camera_for(o->env.task, o->camera)},
                      {"step", goal.step}};
            };
          }};
}

}  // namespace lagea::cli
