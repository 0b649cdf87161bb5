// Where each session of a run trained: one JSON line per start or resume in the run directory's
// where.jsonl (host, CPU, build commit, Slurm job and array ids, restart count). It is kept out of
// eval.csv and summary.json so that those stay equal between a preempted, requeued run and an
// uninterrupted one.
#pragma once

#include <cstdint>
#include <string>

#include "experiments/run_dir.h"

namespace lagea::experiments {

// The line for this process: UTC time, host, CPU, build commit, the step it starts from, and the
// SLURM_JOB_ID, SLURM_ARRAY_JOB_ID, SLURM_ARRAY_TASK_ID and SLURM_RESTART_COUNT it was given (when
// set).
std::string where_ran_line(int64_t from_step);

// Appends where_ran_line(from_step) to dir.where().
void record_where_ran(const RunDir& dir, int64_t from_step);

}  // namespace lagea::experiments
