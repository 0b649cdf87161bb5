// What produced a report's numbers, read from the runs' directories: per method (or experiment
// arm) the feedback source, encoders, budget, build and --set overrides, and the machines.
#pragma once

#include <string>
#include <vector>

#include "experiments/report_document.h"
#include "experiments/report_runs.h"

namespace lagea::experiments {

// Per method: feedback source (the built-in critic named as oracle feedback from simulator
// state, not a VLM), encoders, env steps, builds and the sweep's --set overrides.
Table provenance_table(const Benchmark& b);
// "host (cpu)" of every session of every run, "unknown" when none was recorded.
std::string machines(const Benchmark& b);
// `values` joined by ", ", or `none` when there are none.
std::string joined_or(const std::vector<std::string>& values, const char* none);

}  // namespace lagea::experiments
