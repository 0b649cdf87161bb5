// The plan a sweep directory was made for, saved as <out>/sweep.json: a Slurm array task finds
// its run in it from SLURM_ARRAY_TASK_ID, `lagea sweep --status` and --report-only read it, and
// a second sweep into the same directory must have the same plan (else the run i of an array
// task would be another run).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "experiments/sweep.h"

namespace lagea::experiments {

std::filesystem::path plan_file(const std::filesystem::path& out);

// The fields that say which runs there are and how they train (not jobs, program or out).
std::string plan_json(const SweepPlan& plan);

// The plan saved in `out`, with out set; nullopt when there is none. Throws lagea::Error for a
// malformed file.
std::optional<SweepPlan> load_plan(const std::filesystem::path& out);

// When plan.out holds a plan, checks that it is this one: throws lagea::Error naming the first
// field that differs.
void check_saved_plan(const SweepPlan& plan);

// check_saved_plan, then saves the plan into plan.out if it holds none yet.
void save_or_check_plan(const SweepPlan& plan);

}  // namespace lagea::experiments
