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

#include "experiments/experiment_params.h"
#include "experiments/sweep.h"

namespace lagea::experiments {

struct ExperimentArm {
  std::string name;                  // its label in the report; "" = the methods' own names
  std::vector<std::string> methods;  // methods of the table (shaping/methods.h)
  std::vector<std::string> sets;     // --set overrides of its runs, after the spec's
  std::vector<std::string> tasks;    // its own tasks; empty: the spec's
  std::string variant;               // its own variant; "": the spec's
};

// A viewpoint experiment's zero-shot evaluation: the policy trained with `arm`'s camera,
// evaluated with each of `cameras` (the report says what a camera can and cannot change).
struct ZeroShotCameras {
  std::string arm;
  std::vector<std::string> cameras;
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
  std::vector<ExperimentParam> params;  // what the user passes with --param (external models)
  ZeroShotCameras zero_shot;            // arm "": none
};

// The spec in `text` (a spec file's contents, named `name`); throws lagea::Error naming the bad
// or unknown key.
ExperimentSpec parse_experiment(const std::string& text, const std::string& name);
// The specs in `dir` (every *.toml), sorted by name.
std::vector<ExperimentSpec> list_experiments(const std::filesystem::path& dir);
// The spec NAME in `dir`; throws lagea::Error with the nearest name for an unknown one.
ExperimentSpec find_experiment(const std::filesystem::path& dir, const std::string& name);

// What a run of an experiment may change: the budget, seeds and tasks (smaller, for a try),
// extra --set overrides after the spec's, and the values of its parameters.
struct ExperimentOverrides {
  std::optional<int64_t> steps;
  std::vector<int64_t> seeds;      // empty: the spec's
  std::vector<std::string> tasks;  // empty: the spec's (and each arm's own)
  std::vector<std::string> sets;
  std::map<std::string, std::string> params;
};
// The parameters a run must be given (those without a default).
std::vector<const ExperimentParam*> required_params(const ExperimentSpec& spec);
// Each arm's sweep plan into `out` (jobs and program left for the caller); throws lagea::Error
// for a missing or unknown parameter.
std::vector<SweepPlan> experiment_plans(const ExperimentSpec& spec,
                                        const std::filesystem::path& out,
                                        const ExperimentOverrides& overrides);
// Where an experiment directory keeps its spec (the report reads its arms from it).
std::filesystem::path experiment_file(const std::filesystem::path& out);
// The label of `method`'s runs in `arm`, as the report shows them.
std::string arm_label(const ExperimentArm& arm, const std::string& method);

}  // namespace lagea::experiments
