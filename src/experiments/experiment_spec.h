// A named experiment: one table or figure of the paper as runs of the sweep engine (sweep.h),
// written down once as a spec file in the repository's experiments/ (NAME.toml), then run by
// `lagea experiment run NAME` and reported by `lagea report` (report.h). An experiment has arms:
// each arm is one sweep over the spec's tasks and seeds with its own methods and --set
// overrides, in <out>/<arm>/ (a spec with only `methods` is one unnamed arm, in <out>/).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "experiments/sweep.h"

namespace lagea::experiments {

struct ExperimentArm {
  std::string name;                  // its label in the report; "" = the methods' own names
  std::vector<std::string> methods;  // methods of the table (shaping/methods.h)
  std::vector<std::string> sets;     // --set overrides of its runs, after the spec's
};

struct ExperimentSpec {
  std::string name;         // the file's stem: what `lagea experiment run` takes
  std::string reproduces;   // the paper's table or figure it stands for
  std::string description;  // one line: what it measures
  std::vector<std::string> tasks;
  std::vector<int64_t> seeds;
  std::string variant = "fixed";
  int64_t steps = 0;              // env steps per run, the paper's budget
  std::vector<std::string> sets;  // --set overrides of every run
  std::vector<ExperimentArm> arms;
};

// The spec in `text` (a spec file's contents, named `name`); throws lagea::Error naming the bad
// or unknown key.
ExperimentSpec parse_experiment(const std::string& text, const std::string& name);
// The specs in `dir` (every *.toml), sorted by name.
std::vector<ExperimentSpec> list_experiments(const std::filesystem::path& dir);
// The spec NAME in `dir`; throws lagea::Error with the nearest name for an unknown one.
ExperimentSpec find_experiment(const std::filesystem::path& dir, const std::string& name);

// What a run of an experiment may change: the budget and the seeds (smaller, for a try).
struct ExperimentOverrides {
  std::optional<int64_t> steps;
  std::vector<int64_t> seeds;  // empty: the spec's
};
// Each arm's sweep plan into `out` (jobs and program left for the caller).
std::vector<SweepPlan> experiment_plans(const ExperimentSpec& spec,
                                        const std::filesystem::path& out,
                                        const ExperimentOverrides& overrides);
// Where an experiment directory keeps its spec (the report reads its arms from it).
std::filesystem::path experiment_file(const std::filesystem::path& out);
// The label of `method`'s runs in `arm`, as the report shows them.
std::string arm_label(const ExperimentArm& arm, const std::string& method);

}  // namespace lagea::experiments
