// The paper's appendix figure of successful trajectories: per task one successful episode of
// the scripted expert as a strip of frames from its first step to its first success, one row per
// task, titled with the task, seed and success step (gnuplot composites the rows; the frames are
// the renderer's own). A task whose expert succeeds on none of the seeds tried gets no row and
// is listed instead, as the paper leaves out the task LaGEA never solved.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "env/environment.h"
#include "render/image.h"

namespace lagea::experiments {

struct StripOptions {
  int frames = 6;      // frames per strip, evenly spaced from the reset to the first success
  int size = 128;      // side of a frame in px
  std::string camera;  // "": each task family's default (Meta-World: corner2)
  int tries = 10;      // seeds tried per task (config.seed, +1, ...) for a successful episode
};

struct TaskStrip {
  std::string task;
  uint64_t seed = 0;
  int success_step = -1;   // 1-based env step of the first success; -1: no seed succeeded
  std::vector<int> steps;  // the env step of each frame (0 = after reset)
  render::Image image;     // the frames side by side
};

// The strip of `config`'s task (its variant, seeds from config.seed).
TaskStrip expert_strip(const env::EnvConfig& config, const StripOptions& options);
// The strips with a successful episode as one PNG, a titled row each; throws lagea::Error when
// none has one or gnuplot fails.
void write_trajectory_figure(const std::vector<TaskStrip>& strips,
                             const std::filesystem::path& png);

}  // namespace lagea::experiments
