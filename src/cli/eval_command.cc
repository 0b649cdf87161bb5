#include "cli/command.h"
#include "cli/env_options.h"
#include "experiments/launch.h"

namespace lagea::cli {

Command eval_command() {
  return {"eval", "evaluate a run's deterministic policy from a checkpoint", [](CLI::App& sub) {
            auto a = std::make_shared<experiments::EvalArgs>();
            auto o_episodes = std::make_shared<int>(0);
            sub.add_option("--run", a->run_dir, "run directory")->required();
            sub.add_option("--checkpoint", a->checkpoint, "latest or a checkpoint file")
                ->capture_default_str();
            auto* ep = sub.add_option("--episodes", *o_episodes,
                                      "episodes (default: the run's eval protocol)");
            add_camera_option(sub, a->camera, "camera of the video");
            sub.add_option("--video", a->video, "write the episodes as an animated GIF");
            return [a, ep, o_episodes]() -> nlohmann::json {
              if (*ep) a->episodes = *o_episodes;
              auto [r, step] = experiments::evaluate_run(*a);
              return {{"run", a->run_dir},
                      {"step", step},
                      {"episodes", r.episodes},
                      {"success", r.success_final},
                      {"success_any", r.success_any},
                      {"return", r.mean_return},
                      {"progress", r.progress_mean},
                      {"progress_final", r.progress_final}};
            };
          }};
}

}  // namespace lagea::cli
