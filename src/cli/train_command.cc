#include <fmt/format.h>

#include "cli/command.h"
#include "core/config.h"
#include "experiments/launch.h"
#include "shaping/methods.h"

namespace lagea::cli {

namespace {

// `lagea train --help-config`: every key with its default and reason.
std::string config_help() {
  experiments::RunConfig defaults;
  return describe(config_fields(defaults));
}

// --method's help: the method table, one line each.
std::string method_help() {
  std::string text = "reward method (train.method), one of:";
  for (const auto& m : shaping::method_table())
    text += fmt::format("\n  {:13} {}", m.name, m.description);
  return text;
}

}  // namespace

Command train_command() {
  return {
      "train", "train an agent (SAC and the shaping methods) and write a run directory",
      [](CLI::App& sub) {
        struct Options {
          experiments::TrainArgs args;
          std::string task, variant, method;
          int64_t steps = 0, seed = 0;
          int threads = 0;
          bool help_config = false;
        };
        auto o = std::make_shared<Options>();
        auto* task = sub.add_option("--task", o->task, "task name (env.task), e.g. reach");
        auto* variant = sub.add_option("--variant", o->variant, "fixed|random (env.variant)");
        auto* method = sub.add_option("--method", o->method, method_help());
        auto* steps = sub.add_option("--steps", o->steps, "env steps in total (train.steps)");
        auto* seed = sub.add_option("--seed", o->seed, "run seed (env.seed)");
        auto* threads = sub.add_option("--threads", o->threads, "libtorch threads (train.threads)");
        sub.add_option("--config", o->args.config_file, "TOML file of config values");
        sub.add_option("--set", o->args.sets, "key=value config override (repeatable)");
        sub.add_option("--run-dir", o->args.run_dir, "run directory (default runs/<name>)");
        sub.add_option("--resume", o->args.resume, "continue the run in this directory");
        sub.add_flag("--help-config", o->help_config, "list every config key and exit");
        return [=]() -> nlohmann::json {
          if (o->help_config) {
            fmt::print("{}", config_help());
            return {};
          }
          auto& a = o->args;
          if (*task) a.task = o->task;
          if (*variant) a.variant = o->variant;
          if (*method) a.method = o->method;
          if (*steps) a.steps = o->steps;
          if (*seed) a.seed = o->seed;
          if (*threads) a.threads = o->threads;
          experiments::TrainOptions options = experiments::plan_training(a);
          const char* what = options.restart  ? "restarting"
                             : options.resume ? "resuming"
                                              : "starting";
          fmt::print("{} run {} ({} {} {}, {} steps){}\n", what, options.run_dir.string(),
                     options.config.train.method, options.config.env.task,
                     options.config.env.variant, options.config.train.steps,
                     options.restart ? " from step 0 with its config: it stopped before its "
                                       "first checkpoint"
                                     : "");
          std::fflush(stdout);
          auto config = options.config;
          auto result = experiments::train(std::move(options));
          fmt::print(
              "{} at step {}: eval success {:.2f} (best {:.2f}), {:.1f} min, {:.0f} steps/s\n"
              "run directory: {}\n",
              result.interrupted ? "interrupted (checkpoint written)" : "finished", result.steps,
              result.last_eval.success_final, result.best_success, result.wall_s / 60,
              result.wall_s > 0 ? result.steps / result.wall_s : 0.0, result.run_dir.string());
          return nlohmann::json::parse(experiments::summary_json(result, config));
        };
      }};
}

}  // namespace lagea::cli
