// The encoder probe: does an image encoder's frame-goal similarity track task progress?
// Expert and uniform-random episodes are rendered once; each encoder is then scored on the same
// frames by (a) Spearman correlation between similarity to the goal image and the step index
// along expert episodes up to their first success, (b) ROC-AUC of that similarity separating
// success frames from failure frames (expert and random pooled), (c) milliseconds per frame.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/bounds.h"
#include "encoders/image_encoder.h"
#include "env/environment.h"
#include "render/image.h"

namespace lagea::encoders {

struct ProbeConfig {
  env::EnvConfig env{.variant = "random"};  // random: each episode seed gives a new layout
  int episodes = 3;
  std::string camera;
  int size = 84;

  template <class V>
  void visit(V& v) {
    v.section("env", env);
    v("episodes", episodes, "expert and random episodes each; episode i uses seed + i",
      at_least(1));
    v("camera", camera,
      "camera; empty: the task family's default (Meta-World: corner2, the LaGEA/FuRL camera)");
    v("size", size, "rendered frame side: the pixel-RL training resolution", within(8, 2048));
  }
};

struct ProbeEpisode {
  std::vector<render::Image> frames;  // after reset, then after every step (horizon + 1)
  std::vector<bool> success;          // the task's success test on each frame's state
  int goal = 0;                       // index into ProbeData::goals
};

struct ProbeData {
  std::string instruction;           // the task's LaGEA instruction
  std::vector<render::Image> goals;  // per usable seed: the expert's first success frame
  std::vector<int> goal_steps;       // (goals) frame index of that success in the expert episode
  std::vector<ProbeEpisode> expert;  // (goals) one expert episode per goal
  std::vector<ProbeEpisode> random;  // (goals) a random episode on the same seed
  int skipped = 0;                   // seeds whose expert never succeeded (no goal image)
  double render_ms_per_frame = 0;    // simulation + rendering wall time, for context
};

// Renders the episodes, `workers` seeds at a time (each worker its own environment and GL
// context; the data do not depend on it). Throws lagea::Error for bad config values or worker
// counts, or if no expert succeeds.
ProbeData record_probe(const ProbeConfig& config, int workers = 1);

struct ProbeScore {
  std::string spec;
  int dim = 0;
  double spearman = 0;          // mean over expert episodes
  double spearman_min = 0;      // worst expert episode
  double auc = 0;               // success vs failure frames, pooled
  double ms_per_frame = 0;      // encoding wall time, batched as the encoder's config says
  double cpu_ms_per_frame = 0;  // process CPU time (all threads): the cost on a busy machine
  int64_t frames = 0;           // frames encoded (goal images included)
  // cos(frame, goal) per episode and frame, in ProbeData's order: what the scores summarise
  std::vector<std::vector<double>> expert_similarity, random_similarity;
};

ProbeScore score_encoder(ImageEncoder& encoder, const ProbeData& data);

}  // namespace lagea::encoders
