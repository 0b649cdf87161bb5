#include "experiments/launch.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.h"
#include "env/video.h"
#include "experiments/trainer_state.h"
#include "learn/sac.h"

namespace lagea::experiments {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> flag_assignments(const TrainArgs& a) {
  std::vector<std::string> out;
  if (a.task) out.push_back("env.task=" + *a.task);
  if (a.variant) out.push_back("env.variant=" + *a.variant);
  if (a.method) out.push_back("train.method=" + *a.method);
  if (a.steps) out.push_back(fmt::format("train.steps={}", *a.steps));
  if (a.seed) out.push_back(fmt::format("env.seed={}", *a.seed));
  if (a.threads) out.push_back(fmt::format("train.threads={}", *a.threads));
  return out;
}

// Why `path` cannot be written into (access(2): permission bits, or for root an immutable
// directory or a read-only file system), or "" when it can.
std::string unwritable(const fs::path& path) {
  if (::access(path.c_str(), W_OK | X_OK) == 0) return "";
  return std::strerror(errno);
}

// The directory a new run will create at `dir`: refused, before anything is written, when it is
// a file, lies under a file, or its nearest existing ancestor cannot be written into.
void check_new_run_dir(const fs::path& dir) {
  if (fs::exists(dir) && !fs::is_directory(dir)) {
    fail("run directory '{}' is a file (expected a directory, or a path that does not exist yet)",
         dir.string());
  }
  fs::path existing = fs::absolute(dir);
  while (!fs::exists(existing) && existing.has_relative_path()) existing = existing.parent_path();
  if (!fs::is_directory(existing)) {
    fail("cannot create run directory '{}': '{}' is a file (expected a directory)", dir.string(),
         existing.string());
  }
  if (std::string why = unwritable(existing); !why.empty()) {
    fail("cannot {} run directory '{}': '{}' is not writable ({})",
         existing == fs::absolute(dir) ? "write into" : "create", dir.string(), existing.string(),
         why);
  }
}

// A run to continue at `dir`: refused when it is not a directory or cannot be written into
// (nor its checkpoints/), before any training that could not be saved.
void check_resumed_run_dir(const fs::path& dir) {
  if (fs::exists(dir) && !fs::is_directory(dir)) {
    fail("cannot resume '{}': it is a file (expected a run directory)", dir.string());
  }
  for (const fs::path& d : {dir, RunDir{dir}.checkpoints()}) {
    if (!fs::is_directory(d)) continue;  // config.toml's check names what is missing
    if (std::string why = unwritable(d); !why.empty()) {
      fail(
          "cannot resume '{}': '{}' is not writable ({}; the run writes its logs and checkpoints "
          "there)",
          dir.string(), d.string(), why);
    }
  }
}

RunConfig load_run_config(const fs::path& dir) {
  RunDir run{dir};
  if (!fs::exists(run.config())) {
    fail("'{}' is not a run directory (no config.toml in it)", dir.string());
  }
  RunConfig config;
  configure(config, run.config().string(), {});
  return config;
}

}  // namespace

TrainOptions plan_training(const TrainArgs& args) {
  TrainOptions options;
  options.resume = !args.resume.empty();
  if (options.resume) {
    if (!args.run_dir.empty() && fs::path(args.run_dir) != fs::path(args.resume)) {
      fail(
          "--resume continues '{}' in place; --run-dir '{}' does not apply (copy the directory "
          "to branch a run)",
          args.resume, args.run_dir);
    }
    check_resumed_run_dir(args.resume);
    options.config = load_run_config(args.resume);
    options.run_dir = args.resume;
    // stopped before its first checkpoint: nothing to continue, so start it over, same config
    options.restart = !fs::exists(RunDir{args.resume}.latest_checkpoint());
    options.resume = !options.restart;
  }
  auto sets = args.sets;
  for (auto& s : flag_assignments(args)) sets.push_back(std::move(s));
  configure(options.config, args.config_file, sets);
  if (!options.resume && !options.restart) {
    const auto& c = options.config;
    options.run_dir =
        args.run_dir.empty()
            ? fs::path("runs") / default_run_name(c.env.task, c.train.method, c.env.seed)
            : fs::path(args.run_dir);
    check_new_run_dir(options.run_dir);
    if (fs::exists(RunDir{options.run_dir}.config())) {
      fail("run directory '{}' already holds a run (use --resume {} to continue it)",
           options.run_dir.string(), options.run_dir.string());
    }
  }
  return options;
}

RunEvaluation evaluate_run(const EvalArgs& args, std::FILE* out) {
  RunDir dir{args.run_dir};
  RunConfig config = load_run_config(dir.root);
  learn::set_torch_threads(config.train.threads);
  fs::path checkpoint =
      args.checkpoint == "latest" ? dir.latest_checkpoint() : fs::path(args.checkpoint);
  auto env = make_task_env(config.env);
  learn::Sac agent(config.sac, env->obs_dim(), env->action_dim(), 0);
  learn::ArchiveReader archive(checkpoint.string());
  agent.restore(archive, "agent.");
  const int64_t step = checkpoint_step(archive);
  int episodes = args.episodes.value_or(env->fixed_goal() ? config.eval.episodes_fixed
                                                          : config.eval.episodes_random);
  if (episodes < 1) fail("--episodes {} must be at least 1", episodes);
  std::unique_ptr<env::GifWriter> gif;
  if (!args.video.empty()) {
    gif = std::make_unique<env::GifWriter>(args.video, args.video_size, args.video_size);
  }
  auto record = [&](TrainEnv& e) {
    if (gif) gif->add(e.render(args.camera, args.video_size, args.video_size));
  };
  auto policy = [&agent](std::span<const float> obs, std::span<float> action) {
    agent.act(obs, /*deterministic=*/true, action);
  };
  EvalResult r = evaluate(*env, policy, episodes, eval_seed(config.env.seed), record);
  if (gif) gif->close();
  if (out) {
    fmt::print(out,
               "{} (step {}): {} episodes, success {:.2f} (any step {:.2f}), return {:.1f}, "
               "task progress {:.3f} (final step {:.3f})\n",
               checkpoint.string(), step, r.episodes, r.success_final, r.success_any, r.mean_return,
               r.progress_mean, r.progress_final);
  }
  return {r, step};
}

}  // namespace lagea::experiments
