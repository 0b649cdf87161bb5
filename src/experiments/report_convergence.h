// When each run converged, in env steps and in wall-clock: the first evaluation from which
// final-step success stays at or above a threshold for K evaluations in a row (report_stats.h's
// ConvergenceRule).
#pragma once

#include <string>
#include <vector>

#include "experiments/report_document.h"
#include "experiments/report_runs.h"
#include "experiments/report_stats.h"

namespace lagea::experiments {

struct RunConvergence {
  const ReportRun* run = nullptr;
  int64_t eval = -1;  // the eval.csv row it converged at; -1 if it did not
  double step = 0, wall_s = 0;
};
std::vector<RunConvergence> convergence(const Benchmark& b, const ConvergenceRule& rule);

// The definition in words, with the machines the wall-clock was measured on.
std::string convergence_definition(const Benchmark& b, const ConvergenceRule& rule);
// Per task and method: runs converged of runs evaluated, mean env steps and minutes of those.
Table convergence_summary(const Benchmark& b, const std::vector<RunConvergence>& runs);
// One row per run.
Table convergence_table(const std::vector<RunConvergence>& runs);

}  // namespace lagea::experiments
