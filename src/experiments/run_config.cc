#include "experiments/run_config.h"

#include <filesystem>
#include <thread>
#include <tuple>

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

namespace {

// feedback.vlm = replay:RUN/feedback.jsonl serves RUN's reflections by episode id: only a run of
// the same task, variant and seed has those episodes, which RUN/config.toml says.
void check_replay_source(const RunConfig& c) {
  if (!c.feedback.vlm.starts_with("replay:")) return;
  std::filesystem::path log = c.feedback.vlm.substr(7);
  std::filesystem::path source_toml = log.parent_path() / "config.toml";
  if (!std::filesystem::is_regular_file(log) || !std::filesystem::exists(source_toml)) {
    fail(
        "config key 'feedback.vlm': '{}' is not a run's feedback.jsonl (expected "
        "RUN/feedback.jsonl "
        "with RUN/config.toml beside it)",
        log.string());
  }
  RunConfig source;
  configure(source, source_toml.string(), {});
  const auto& [task, variant, seed] =
      std::tie(source.env.task, source.env.variant, source.env.seed);
  if (task != c.env.task || variant != c.env.variant || seed != c.env.seed) {
    fail(
        "config key 'feedback.vlm': '{}' holds the reflections of task {} ({}) seed {}; this run "
        "is task {} ({}) seed {} (a replay serves the episodes of the same task, variant and seed)",
        log.string(), task, variant, seed, c.env.task, c.env.variant, c.env.seed);
  }
}

}  // namespace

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
  if (c.shaping.reward.absolute && c.shaping.reward.linear_delta) {
    fail(
        "config keys 'shaping.reward.absolute' and 'shaping.reward.linear_delta' are both true: "
        "absolute potentials have no delta to make linear (choose one)");
  }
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
  check_replay_source(c);
}

std::string to_toml(RunConfig config) { return lagea::to_toml(config_fields(config)); }

}  // namespace lagea::experiments
