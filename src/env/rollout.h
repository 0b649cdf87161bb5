// Running a policy (scripted expert or uniform random) for a few episodes and counting success,
// optionally recording a GIF. Shared by `lagea rollout`, the tests and the benchmarks.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "env/environment.h"

namespace lagea::env {

struct RolloutOptions {
  std::string policy = "expert";  // expert | random
  int episodes = 10;              // episode i is reset with seed + i
  uint64_t seed = 0;              // first episode seed (also seeds the random policy)
  std::string video;              // GIF path; "" = no video
  std::string camera;             // video camera; "": the family's default
  int video_size = 160;           // video frame side in pixels
  int video_every = 2;  // keep every n-th step in the video (Meta-World's 80 Hz -> 40 fps)
};

struct EpisodeResult {
  bool any_success = false;    // success on any step
  bool final_success = false;  // success on the last step (the horizon's, or a divergence's)
  int first_success = -1;      // 1-based step of the first success, -1 if none
  double mean_progress = 0;    // the task's progress (Step::progress) over the episode's steps
  double final_progress = 0;   // and at its last step
};

struct RolloutSummary {
  std::vector<EpisodeResult> episodes;
  double any_rate() const;
  double final_rate() const;
  double mean_first_success() const;  // over episodes that succeeded; -1 if none did
  double mean_progress() const;       // of the episodes' mean_progress
  double final_progress() const;      // of the episodes' final_progress
};

// `on_episode` (optional) is called after each episode with its index and result.
RolloutSummary rollout(Environment& env, const RolloutOptions& options,
                       const std::function<void(int, const EpisodeResult&)>& on_episode = {});

}  // namespace lagea::env
