#include <fmt/format.h>

#include <iostream>

#include "cli/command.h"
#include "cli/env_options.h"
#include "env/rollout.h"

namespace lagea::cli {

Command rollout_command() {
  return {"rollout", "run the scripted expert or a random policy and report success rates",
          [](CLI::App& sub) {
            struct Options {
              env::EnvConfig env;
              env::RolloutOptions rollout;
            };
            auto o = std::make_shared<Options>();
            add_env_options(sub, o->env);
            sub.add_option("--policy", o->rollout.policy, "expert or random")
                ->check(CLI::IsMember({"expert", "random"}))
                ->capture_default_str();
            sub.add_option("--episodes", o->rollout.episodes, "episodes (episode i uses seed + i)")
                ->capture_default_str();
            sub.add_option("--video", o->rollout.video, "write an animated GIF of all episodes");
            add_camera_option(sub, o->rollout.camera, "video camera");
            return [o]() -> nlohmann::json {
              o->rollout.seed = static_cast<uint64_t>(o->env.seed);
              env::Environment environment(o->env);
              const auto summary =
                  env::rollout(environment, o->rollout, [&](int i, const env::EpisodeResult& r) {
                    std::cerr << fmt::format(
                        "episode {}/{}: final {} first success {} progress {:.3f} (final {:.3f})\n",
                        i + 1, o->rollout.episodes, r.final_success ? "yes" : "no", r.first_success,
                        r.mean_progress, r.final_progress);
                  });
              const std::string variant = environment.goal_observable() ? "random" : "fixed";
              std::cout << fmt::format(
                  "{} ({}, {} policy, {} episodes from seed {}): success any-step {:.0f}%, "
                  "final-step {:.0f}%, mean first-success step {:.1f}, task progress {:.3f} "
                  "(final step {:.3f})\n",
                  environment.task().name, variant, o->rollout.policy, o->rollout.episodes,
                  o->env.seed, 100 * summary.any_rate(), 100 * summary.final_rate(),
                  summary.mean_first_success(), summary.mean_progress(), summary.final_progress());
              if (!o->rollout.video.empty()) std::cout << "wrote " << o->rollout.video << "\n";
              return {{"task", environment.task().name},
                      {"variant", variant},
                      {"policy", o->rollout.policy},
                      {"episodes", o->rollout.episodes},
                      {"seed", o->env.seed},
                      {"assets", o->env.assets},
                      {"success_any", summary.any_rate()},
                      {"success_final", summary.final_rate()},
                      {"mean_first_success_step", summary.mean_first_success()},
                      {"progress", summary.mean_progress()},
                      {"progress_final", summary.final_progress()},
                      {"video", o->rollout.video}};
            };
          }};
}

}  // namespace lagea::cli
