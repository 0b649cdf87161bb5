#include <fmt/format.h>

#include "cli/command.h"
#include "core/files.h"
#include "experiments/reward_probe.h"
#include "experiments/reward_probe_report.h"
#include "learn/sac.h"

namespace lagea::cli {
namespace {

namespace fs = std::filesystem;

struct ProbeRunOptions {
  fs::path run;
  int episodes = 40;  // 40 x 500 steps of Meta-World: ~1 min to replay, ±0.3 chance Spearman
  int threads = 1;
  fs::path out;  // default RUN_DIR/probe-run
};

}  // namespace

Command probe_run_command() {
  return {
      "probe-run",
      "score a run's shaping signal on its own training episodes, with its checkpoint's heads",
      [](CLI::App& sub) {
        auto o = std::make_shared<ProbeRunOptions>();
        sub.add_option("--run", o->run,
                       "run directory (its config.toml, episodes.jsonl and "
                       "checkpoint)")
            ->required();
        sub.add_option("--episodes", o->episodes,
                       "training episodes replayed, evenly spaced from the run's first to its last")
            ->capture_default_str();
        sub.add_option("--threads", o->threads, "libtorch threads")->capture_default_str();
        sub.add_option("--out", o->out,
                       "report directory: report.md, report.json, feedback.jsonl (default: "
                       "RUN_DIR/probe-run)");
        sub.footer(
            "The reward probe's scores (see probe-reward, docs/probe.md) on the states the run's "
            "policy visited: each replayed episode's return under the method's signal against "
            "its place in training (quality) and its task progress, the AUC of success steps, "
            "and per step the Spearman with task progress. The heads are the checkpoint's, not "
            "the ones each episode trained under.");
        return [o]() -> nlohmann::json {
          learn::set_torch_threads(o->threads);
          fs::path out = o->out.empty() ? o->run / "probe-run" : o->out;
          fmt::print("{}: replaying {} training episodes\n", o->run.string(), o->episodes);
          std::fflush(stdout);
          experiments::RewardProbeResult result =
              experiments::probe_run(o->run, o->episodes, out / "feedback.jsonl", stdout);
          std::string table = experiments::probe_markdown(result);
          fmt::print("\n{}", table);
          write_file_atomic(out / "report.md", fmt::format("# Run probe\n\nMade by `{}`.\n\n{}",
                                                           command_line(), table));
          nlohmann::json json = experiments::to_json(result);
          write_file_atomic(out / "report.json", json.dump(2) + "\n");
          fmt::print("wrote {} and {}\n", (out / "report.md").string(),
                     (out / "report.json").string());
          return {{"out", out.string()}, {"result", json}};
        };
      }};
}

}  // namespace lagea::cli
