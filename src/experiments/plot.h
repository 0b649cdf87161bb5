// Learning curve of a run directory as a PNG, drawn by hand (no plotting package in Debian fits
// a C++ program): eval success at the final step (blue) and at any step (orange), and the
// training episodes' success rate over the last 20 episodes (grey), against env steps.
#pragma once

#include <filesystem>

namespace lagea::experiments {

// Reads RUN_DIR/eval.csv and metrics.csv and writes `png`; throws lagea::Error if they are
// missing or malformed.
void plot_run(const std::filesystem::path& run_dir, const std::filesystem::path& png);

}  // namespace lagea::experiments
