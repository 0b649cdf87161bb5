// `lagea sweep --status`: where each run of a sweep stands, read from its run directory (so it
// works for local and Slurm sweeps alike), and the Slurm job's tasks from squeue/sacct.
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "experiments/sweep.h"

namespace lagea::experiments {

enum class RunState {  // in state_name's order
  kDone,               // summary.json of a finished run
  kRunning,            // a process holds its RunDirLock
  kStopped,            // checkpointed on a stop signal; rerunning (or its requeued task) resumes it
  kFailed,             // started (it has a <run>.log) and ended otherwise: the log says why
  kPending,            // not started
};

const char* state_name(RunState state);
RunState run_state(const SweepRun& run);

// Prints a line per run and the counts; for a Slurm sweep also what squeue and sacct say of
// its last job (or why they could not). Returns the counts per state as JSON.
nlohmann::json print_sweep_status(const SweepPlan& plan, std::FILE* out = stdout);

}  // namespace lagea::experiments
