// Learning curves drawn by gnuplot (gnuplot.h): one run, or several runs of one experiment
// (seeds) banded as their mean with a min-max band. Panels against env steps: success (eval at
// the final step and at any step, training episodes), return, the shaped reward's components,
// coefficients (rho, alpha_fb, SAC's temperature), alignment losses and SAC's losses; a panel
// appears when some run logged one of its columns (a sac run has no shaping panels).
#pragma once

#include <filesystem>
#include <vector>

#include "experiments/run_dir.h"

namespace lagea::experiments {

// Reads each run directory's metrics.csv and eval.csv (and config.toml for the title) and
// writes the figure to `png` and `svg`; throws lagea::Error for a missing or malformed log or a
// missing gnuplot.
void plot_runs(const std::vector<std::filesystem::path>& run_dirs, const std::filesystem::path& png,
               const std::filesystem::path& svg);

// At the end of training: the run's curves.png and curves.svg, or one line on stderr saying
// why not (gnuplot missing or failing): a figure never fails a finished run.
void plot_finished_run(const RunDir& dir);

}  // namespace lagea::experiments
