// The Slurm launcher of a sweep: one sbatch job array, one array task per run of the plan.
// Slurm does the scheduling; lagea writes the script, submits it, and runs one array task.
//
// Preemption: each task asks for SIGUSR1 `warn_s` seconds before its time limit. The batch
// shell passes it (and a SIGTERM) on to `lagea train`, which checkpoints and exits with 3; the
// shell then requeues its task (`scontrol requeue`), and the requeued task resumes the run from
// its checkpoint, so the run ends as an uninterrupted one would (docs/experiments.md).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "experiments/sweep.h"

namespace lagea::experiments {

struct SlurmOptions {
  int cpus_per_task = 1;  // one libtorch thread per run, as the local sweep (same numbers)
  std::string time;       // --time limit per task, e.g. 12:00:00 ("" = the partition's default)
  std::string mem;        // --mem per task, e.g. 8G ("" = the partition's default)
  std::string partition;  // "" = the cluster's default partition
  std::string account;    // "" = the user's default account
  std::vector<std::string> sbatch_lines;  // more options, "--qos=long" or "#SBATCH --qos=long"
  int warn_s = 300;  // SIGUSR1 this long before the time limit: checkpoint and requeue
};

// Slurm's --array list of indices, ranges compressed: {0,1,2,5} -> "0-2,5".
std::string array_spec(const std::vector<size_t>& indices);

// The sbatch script running the runs `indices` of sweep_runs(plan) through `program`.
std::string slurm_script(const SweepPlan& plan, const SlurmOptions& options,
                         const std::vector<size_t>& indices);

// The indices in sweep_runs(plan) of the runs not finished yet.
std::vector<size_t> unfinished_runs(const SweepPlan& plan);

// <out>/slurm_jobs: the id of each job array submitted for the sweep, one a line.
std::filesystem::path slurm_jobs_file(const std::filesystem::path& out);
// The last of them, "" when none was submitted.
std::string last_slurm_job(const std::filesystem::path& out);

// Saves the plan (refusing a directory made by another one) and the script into plan.out and
// submits it with `sbatch --parsable`. Returns the job id, "" when every run is finished.
// Throws lagea::Error, with nothing of the directory lost, when sbatch is not on PATH, when a
// job of this sweep is still queued, or when sbatch fails (its error line).
std::string submit_sweep(const SweepPlan& plan, const SlurmOptions& options);

// One array task: the run number SLURM_ARRAY_TASK_ID of the plan saved in `out`. Replaces
// this process by its `lagea train` (start or --resume, output appended to <run>.log); returns
// only when the run is finished already. Throws lagea::Error without a plan or a valid index.
void run_array_task(const std::filesystem::path& out, const std::string& program);

}  // namespace lagea::experiments
