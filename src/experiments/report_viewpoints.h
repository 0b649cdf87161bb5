// A viewpoint experiment's section of the report: the paper's zero-shot table (the policy trained
// with one camera, evaluated "at" held-out cameras) beside what a camera really changes here.
#pragma once

#include <vector>

#include "experiments/report_document.h"
#include "experiments/report_runs.h"

namespace lagea::experiments {

// The section; none when `b` has no zero-shot cameras (not a viewpoint experiment).
std::vector<Block> viewpoint_section(const Benchmark& b);

}  // namespace lagea::experiments
