// The learning benchmark: methods x tasks x seeds, each a `lagea train` child process (one
// libtorch thread each, `jobs` at a time: on 2 cores two single-thread runs beat one two-thread
// run, platform.md), then its results: results.csv here, results.md and the report (report.h).
// A sweep directory is resumable: finished runs are kept, interrupted ones resumed. On a cluster
// the same runs are a Slurm job array instead (slurm.h); the plan is saved in the directory
// (sweep_plan_file.h).
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace lagea::experiments {

struct SweepPlan {
  std::vector<std::string> methods, tasks;
  std::vector<int64_t> seeds;
  std::string variant = "fixed";
  int64_t steps = 0;
  int jobs = 2;                   // runs at a time
  std::filesystem::path out;      // sweep directory: one run directory per (task, method, seed)
  std::vector<std::string> sets;  // --set overrides passed to every run
  std::string program;            // the lagea binary the children run
};

struct SweepRun {
  std::string task, method;
  int64_t seed = 0;
  std::filesystem::path dir;
};

// One run directory per (task, method, seed), named <task>__<method>__<seed>, in this order
// (a Slurm array task's index is its place in it).
std::vector<SweepRun> sweep_runs(const SweepPlan& plan);

// Throws lagea::Error for an invalid plan: no runs, an unknown method or task, a bad --set.
void check_sweep_plan(const SweepPlan& plan);

// Whether the run has a summary.json of a run that was not interrupted.
bool run_finished(const SweepRun& run);

// The `lagea train` command line of a run: --resume when it has a checkpoint, else a fresh
// start (removing what a run that died before its first checkpoint left behind); the sweep's
// steps and one libtorch thread either way.
std::vector<std::string> train_args(const SweepPlan& plan, const SweepRun& run);

// The outcome of one finished run, read from its summary.json.
struct SweepOutcome {
  SweepRun run;
  bool finished = false;  // summary.json exists and the run was not interrupted
  double success = 0, success_any = 0, best_success = 0, wall_s = 0;
  int64_t steps = 0, first_solved_step = -1;
};

// Trains every run that is not finished, `jobs` at a time (saving the plan in plan.out, or
// refusing a directory made by another plan), with a line per started and finished
// run on `log`. SIGINT/SIGTERM stop the children (they checkpoint) and return early, true;
// rerunning continues. Throws lagea::Error for an invalid plan.
bool run_sweep(const SweepPlan& plan, std::FILE* log = stdout);

// The run's outcome from its summary.json (only `run` and finished=false when not finished).
SweepOutcome read_outcome(const SweepRun& run);
std::vector<SweepOutcome> collect_sweep(const SweepPlan& plan);

// results.csv: one row per run. (results.md and the full report come from report.h.)
std::string sweep_csv(const std::vector<SweepOutcome>& outcomes);
// The rows of a results.csv back (its header checked; `dir` of each run left empty); throws
// lagea::Error naming `name` and the line for a malformed one.
std::vector<SweepOutcome> parse_sweep_csv(const std::string& csv, const std::string& name);

}  // namespace lagea::experiments
