// The environment flags that task-based subcommands (render --task, rollout, goal-image) share.
#pragma once

#include <CLI/CLI.hpp>

#include "env/environment.h"

namespace lagea::cli {

// Adds --task (required unless `task_required` is false), --variant, --seed and --assets.
inline void add_env_options(CLI::App& sub, env::EnvConfig& config, bool task_required = true) {
  auto* task =
      sub.add_option("--task", config.task,
                     "task: reach, reach-v2, reach-v2-goal-hidden, ... (see `lagea tasks`)");
  if (task_required) task->required();
  sub.add_option("--variant", config.variant, "fixed (goal hidden) or random (goal observable)")
      ->check(CLI::IsMember({"fixed", "random"}))
      ->capture_default_str();
  sub.add_option("--seed", config.seed, "run seed")->capture_default_str();
  sub.add_option("--assets", config.assets,
                 "the family's upstream asset directory, e.g. Meta-World's (default: our scenes)");
}

// Adds --camera; left empty it means the task family's default camera (Meta-World: corner2).
inline void add_camera_option(CLI::App& sub, std::string& camera, const std::string& what) {
  sub.add_option("--camera", camera, what + " (default: the task family's, see `lagea tasks`)");
}

}  // namespace lagea::cli
