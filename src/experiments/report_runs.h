// The runs a report is about, read back from their directories: each run's outcome
// (summary.json), its evaluations (eval.csv), and what produced it (config.toml: feedback source
// and encoders; where.jsonl: the machines and the build each session ran).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "experiments/sweep.h"

namespace lagea::experiments {

// What produced a run's numbers.
struct RunProvenance {
  std::string method;         // the method of the table it ran (a report may label it otherwise)
  std::string label;          // train.label: what a run directory's report calls its method
  std::string feedback;       // "builtin", "openai:URL", "replay:FILE" (config feedback.vlm)
  std::string vlm_model;      // feedback.model (what an openai: server is asked for)
  std::string image_encoder;  // image_encoder.spec
  std::string text_encoder;   // text_encoder.spec
  // the sweep's --set overrides (sweep.json, an arm's included); none for a run of no sweep
  std::optional<std::vector<std::string>> sets;
  std::vector<std::string> hosts, cpus, commits;  // one per distinct session value, in order
  bool has_config = false;                        // config.toml was there to read
};

// A run's evaluations, one entry per eval.csv row (none when it has no eval.csv).
struct EvalCurve {
  std::vector<double> step, success, success_any, wall_s;
};

struct ReportRun {
  SweepOutcome outcome;  // task, method, seed, finished and the final numbers
  EvalCurve evals;
  RunProvenance provenance;
};

// A learning benchmark: methods and tasks in the order the tables show them, and its runs
// (finished or not).
struct Benchmark {
  std::vector<std::string> methods, tasks;
  std::vector<int64_t> seeds;  // sorted
  std::string variant;         // "fixed", "random", or both joined when runs differ
  int64_t steps = 0;           // env steps per run (the largest, when runs differ)
  std::vector<ReportRun> runs;
  // a viewpoint experiment's zero-shot cameras, `arm` its trained arm's label (none: "")
  std::string zero_shot_arm;
  std::vector<std::string> zero_shot_cameras;
};

// Every run of the sweep's plan, in its order.
Benchmark load_sweep(const SweepPlan& plan);
// Each directory is an experiment directory (experiment.toml: each arm's sweep, its runs labelled
// by arm), a sweep directory (sweep.json: its plan's runs), a run directory (summary.json, or
// config.toml in its first session) or a directory of run directories; or a results.csv file
// (a sweep's final numbers as committed: no evaluations or provenance). Methods and tasks in the
// order first met. Throws lagea::Error for a directory holding no run.
Benchmark load_benchmark(const std::vector<std::filesystem::path>& dirs);

// Appends `v` to `values` unless it is empty or there already (provenance lists keep order).
void add_distinct(std::vector<std::string>& values, const std::string& v);

}  // namespace lagea::experiments
