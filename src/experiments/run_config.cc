#include "experiments/run_config.h"

#include <thread>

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
  RunConfig copy = c;  // each key's own range (core/bounds.h), also for configs built in code
  auto fields = config_fields(copy);
  check_ranges(fields);
  auto ordered = [](const char* low_key, double low, const char* high_key, double high) {
    if (low > high) fail("config key '{}': {} exceeds '{}' = {}", low_key, low, high_key, high);
  };
  ordered("shaping.reward.alpha_min", c.shaping.reward.alpha_min, "shaping.reward.alpha_max",
          c.shaping.reward.alpha_max);
  ordered("shaping.rho.min", c.shaping.rho.min, "shaping.rho.max", c.shaping.rho.max);
  if (unsigned cores = std::thread::hardware_concurrency(); cores > 0 && c.train.threads > cores) {
    fail(
        "config key 'train.threads': {} exceeds this machine's {} cores (more threads than cores "
        "only slow libtorch down)",
        c.train.threads, cores);
  }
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
