#include <fmt/format.h>

#include <iostream>

#include "cli/command.h"
#include "cli/env_options.h"
#include "experiments/trajectory_strip.h"
#include "tasks/registry.h"

namespace lagea::cli {
namespace {

struct StripFlags {
  env::EnvConfig env;
  std::vector<std::string> tasks = {"metaworld"};  // a family stands for its tasks
  experiments::StripOptions strip;
  std::string out = "trajectories.png";
};

nlohmann::json draw(const StripFlags& f) {
  std::vector<experiments::TaskStrip> strips;
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& task : tasks::tasks_named(f.tasks)) {
    env::EnvConfig config = f.env;
    config.task = task;
    strips.push_back(experiments::expert_strip(config, f.strip));
    const auto& s = strips.back();
    std::cerr << (s.success_step > 0
                      ? fmt::format("{}: seed {}, first success at step {}\n", task, s.seed,
                                    s.success_step)
                      : fmt::format("{}: no successful episode in {} seeds: left out\n", task,
                                    f.strip.tries));
    rows.push_back({{"task", task}, {"seed", s.seed}, {"success_step", s.success_step}});
  }
  experiments::write_trajectory_figure(strips, f.out);
  std::cout << fmt::format("wrote {}\n", f.out);
  return {{"out", f.out}, {"tasks", rows}};
}

}  // namespace

Command trajectory_strip_command() {
  return {
      "trajectory-strip",
      "one successful episode per task as a strip of frames (the paper's appendix figure of "
      "successful trajectories), from the scripted expert",
      [](CLI::App& sub) {
        auto f = std::make_shared<StripFlags>();
        sub.add_option("--tasks", f->tasks, "comma-separated tasks, families or all")
            ->delimiter(',')
            ->capture_default_str();
        sub.add_option("--variant", f->env.variant, "fixed or random goals")
            ->check(CLI::IsMember({"fixed", "random"}))
            ->capture_default_str();
        sub.add_option("--seed", f->env.seed, "first seed tried per task")->capture_default_str();
        sub.add_option("--frames", f->strip.frames, "frames per strip")
            ->check(CLI::Range(2, 32))
            ->capture_default_str();
        sub.add_option("--size", f->strip.size, "side of a frame in px")
            ->check(CLI::Range(16, 512))
            ->capture_default_str();
        sub.add_option("--tries", f->strip.tries, "seeds tried per task")
            ->check(CLI::PositiveNumber)
            ->capture_default_str();
        add_camera_option(sub, f->strip.camera, "camera of the frames");
        sub.add_option("--out", f->out, "PNG file to write")->capture_default_str();
        return [f]() -> nlohmann::json { return draw(*f); };
      }};
}

}  // namespace lagea::cli
