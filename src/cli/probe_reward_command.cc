#include <fmt/format.h>

#include <sstream>

#include "cli/command.h"
#include "cli/env_options.h"
#include "core/error.h"
#include "core/files.h"
#include "experiments/reward_probe.h"
#include "experiments/reward_probe_report.h"
#include "experiments/run_dir.h"
#include "learn/sac.h"
#include "tasks/registry.h"

namespace lagea::cli {
namespace {

namespace fs = std::filesystem;

struct ProbeRewardOptions {
  experiments::RunConfig config;
  experiments::RewardProbeConfig probe;
  std::vector<std::string> variants;
  std::string config_file;
  std::vector<std::string> sets;
  fs::path out = "runs/probe-reward";
};

std::string variant_help() {
  std::string text = "probed variants, comma-separated (default: all), of:";
  for (const auto& v : experiments::probe_variants())
    text += fmt::format("\n  {:24} {}", v.name, v.what);
  return text;
}

void add_options(CLI::App& sub, ProbeRewardOptions& o) {
  add_env_options(sub, o.config.env);
  sub.add_option("--variants", o.variants, variant_help())->delimiter(',');
  sub.add_option("--epsilons", o.probe.epsilons,
                 "quality levels: chance of a random action instead of the expert's")
      ->delimiter(',')
      ->capture_default_str();
  sub.add_option("--train-episodes", o.probe.train_episodes,
                 "episodes per level the heads train on")
      ->capture_default_str();
  sub.add_option("--heldout-episodes", o.probe.heldout_episodes,
                 "episodes per level that are only scored")
      ->capture_default_str();
  sub.add_option("--updates", o.probe.updates, "head updates on the training episodes")
      ->capture_default_str();
  sub.add_option("--config", o.config_file, "TOML file of run config values (as lagea train)");
  sub.add_option("--set", o.sets, "key=value run config override (repeatable, as lagea train)");
  sub.add_option("--out", o.out, "report directory: report.md, report.json, feedback/")
      ->capture_default_str();
  sub.footer(
      "--task all probes every registered task, --task a,b the tasks or families listed (e.g. "
      "metaworld,fetch-push). Scores are on the "
      "held-out episodes only: "
      "Spearman of the episode's return under each signal with its quality level (1 - epsilon) "
      "and with its mean task progress, ROC-AUC of the per-step value for steps of episodes "
      "with a success against those without, and the gap of its mean on success steps over "
      "failure steps. See docs/probe.md.");
}

// A comma-separated list of tasks, families or "all"; each name checked before anything is
// recorded (an unknown one fails naming the known ones).
std::vector<std::string> probe_tasks(const std::string& spec) {
  std::vector<std::string> names;
  std::stringstream in(spec);
  for (std::string name; std::getline(in, name, ',');) names.push_back(name);
  const auto tasks = lagea::tasks::tasks_named(names);
  if (tasks.empty()) fail("--task: no task given");
  return tasks;
}

}  // namespace

Command probe_reward_command() {
  return {
      "probe-reward", "score each method's shaping signal on held-out episodes of graded quality",
      [](CLI::App& sub) {
        auto o = std::make_shared<ProbeRewardOptions>();
        o->config.env.variant = "fixed";  // the paper's main table, as the sweep
        add_options(sub, *o);
        return [o]() -> nlohmann::json {
          std::vector<std::string> tasks = probe_tasks(o->config.env.task);
          o->config.env.task = tasks.front();  // "all" is no task to validate
          experiments::configure(o->config, o->config_file, o->sets);
          learn::set_torch_threads(o->config.train.threads);
          if (o->variants.empty()) {
            for (const auto& v : experiments::probe_variants()) o->variants.push_back(v.name);
          }
          std::vector<experiments::RewardProbeResult> results;
          std::string report = fmt::format("# Reward probe\n\nMade by `{}`.\n\n", command_line());
          nlohmann::json json = nlohmann::json::array();
          for (const auto& task : tasks) {
            experiments::RunConfig config = o->config;
            config.env.task = task;
            fmt::print("{} ({}): recording {} x {} episodes\n", task, config.env.variant,
                       o->probe.epsilons.size(),
                       o->probe.train_episodes + o->probe.heldout_episodes);
            std::fflush(stdout);
            results.push_back(experiments::probe_rewards(config, o->probe, o->variants,
                                                         o->out / "feedback" / task, stdout));
            std::string table = experiments::probe_markdown(results.back());
            fmt::print("\n{}", table);
            report += table;
            json.push_back(experiments::to_json(results.back()));
            // after every task, so a long --task all run can be read (and stopped) early
            std::string summary =
                tasks.size() > 1 ? experiments::probe_summary_markdown(results) : "";
            fs::create_directories(o->out);
            write_file_atomic(o->out / "report.md", report + summary);
            write_file_atomic(o->out / "report.json", json.dump(2) + "\n");
          }
          if (tasks.size() > 1) fmt::print("{}", experiments::probe_summary_markdown(results));
          fmt::print("wrote {} and {}\n", (o->out / "report.md").string(),
                     (o->out / "report.json").string());
          return {{"out", o->out.string()}, {"tasks", json}};
        };
      }};
}

}  // namespace lagea::cli
