// `lagea report`: a learning benchmark's runs as a Markdown report (report.md beside its
// figures/) and one self-contained HTML page (report.html, figures embedded): the paper's
// success table under both protocols, IQM and mean with stratified-bootstrap CIs, probabilities
// of improvement, performance profiles, learning curves per task, convergence per run, and what
// produced the numbers. A sweep's results.md is the table part of it (docs/experiments.md).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "experiments/report_runs.h"
#include "experiments/report_stats.h"

namespace lagea::experiments {

struct ReportOptions {
  BootstrapOptions bootstrap;
  ConvergenceRule convergence;
  uint64_t seed = 0;  // the bootstrap's Rng: the same runs always give the same report
};

struct ReportFiles {
  std::filesystem::path markdown, html;
};

// Writes report.md, report.html and figures/*.png into `out` (created); throws lagea::Error
// when gnuplot is missing or fails.
ReportFiles write_report(const Benchmark& b, const ReportOptions& options,
                         const std::filesystem::path& out);

// A sweep's results.md: the success table under both protocols, and the runs finished.
std::string results_markdown(const Benchmark& b);

}  // namespace lagea::experiments
