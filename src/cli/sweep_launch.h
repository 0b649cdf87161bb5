// What `lagea sweep` and `lagea experiment run` share: the launcher and its Slurm options, a
// plan submitted as a job array, and a finished plan's results (results.md, results.csv, the
// report).
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "experiments/slurm.h"
#include "experiments/sweep.h"

namespace lagea::cli {

struct LaunchFlags {
  std::string launcher = "local";  // local: child processes here; slurm: a job array
  experiments::SlurmOptions slurm;
  bool dry_run = false;  // slurm: print the script, submit nothing
};
void add_launch_options(CLI::App& sub, LaunchFlags& f);

// Submits the plan's unfinished runs as one job array (or prints its script).
nlohmann::json submit_to_slurm(experiments::SweepPlan p, const LaunchFlags& f);

// results.md and results.csv of the plan's runs, printed too; "interrupted" in the JSON when
// `stopped` (main then exits with 3).
nlohmann::json write_results(const experiments::SweepPlan& p, bool stopped);
// Then the full report of `dirs` into `out`, which a missing gnuplot only skips (with a note):
// the tables never depend on it.
void write_report_or_note(const std::vector<std::filesystem::path>& dirs,
                          const std::filesystem::path& out);
// write_results, then the sweep's own report in <out>/report.
nlohmann::json write_results_and_report(const experiments::SweepPlan& p, bool stopped);

}  // namespace lagea::cli
