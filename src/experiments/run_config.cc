#include "experiments/run_config.h"

#include "core/config.h"
#include "core/error.h"
#include "tasks/registry.h"

namespace lagea::experiments {

void configure(RunConfig& config, const std::string& file, const std::vector<std::string>& sets) {
  RunConfig changed = config;
  auto fields = config_fields(changed);
  if (!file.empty()) apply_toml_file(fields, file);
  for (const auto& s : sets) apply_override(fields, s);
  validate(changed);
  config = std::move(changed);
}

void validate(const RunConfig& c) {
  auto positive = [](const char* key, int64_t v) {
    if (v < 1) fail("config key '{}': {} must be at least 1", key, v);
  };
  positive("train.steps", c.train.steps);
  positive("train.updates_per_step", c.train.updates_per_step);
  positive("train.threads", c.train.threads);
  positive("train.checkpoint_every", c.train.checkpoint_every);
  positive("eval.every", c.eval.every);
  positive("eval.episodes_random", c.eval.episodes_random);
  positive("eval.episodes_fixed", c.eval.episodes_fixed);
  positive("replay.capacity", c.replay.capacity);
  positive("sac.hidden", c.sac.hidden);
  positive("sac.batch_size", c.sac.batch_size);
  positive("frames.size", c.frames.size);
  if (c.train.warmup < 0) fail("config key 'train.warmup': {} must be >= 0", c.train.warmup);
  if (c.env.seed < 0) fail("config key 'env.seed': {} must be >= 0", c.env.seed);
  c.delivery.validate();
  tasks::resolve_task_name(c.env.task);  // an unknown task fails here, naming the known ones
  // one source of the task reward: the shaping methods define theirs from the success flag
  if (c.env.reward == "dense" && c.train.method != "sac") {
    fail(
        "config key 'env.reward': dense is the oracle baseline of method sac; method '{}' "
        "shapes the sparse task reward (use env.reward=sparse)",
        c.train.method);
  }
}

std::string to_toml(RunConfig config) { return lagea::to_toml(config_fields(config)); }

}  // namespace lagea::experiments
