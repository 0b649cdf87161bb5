// A picture of what the feedback saw in one training episode: a strip of its frames, re-rendered
// by replaying its trace (episode_traces.h), with the method's key frames and the frames the
// reflection cited marked; the goal-similarity curve and the per-step weights under it; the
// reflection's code, explanation, fix and summary and who wrote it (built-in critic or which
// VLM), from feedback.jsonl. Drawn by gnuplot (gnuplot.h) as RUN_DIR/cards/episode_<N>.png.
#pragma once

#include <cstdint>
#include <filesystem>

#include "core/bounds.h"
#include "experiments/train_env.h"

namespace lagea::experiments {

struct CardConfig {
  int64_t every = 0;
  int frames = 8;
  int size = 160;

  template <class V>
  void visit(V& v) {
    v("every", every,
      "training draws the card of every this-many-th episode (0: none; `lagea episode-card` "
      "draws any later): each replays its episode and runs gnuplot, ~0.5 s of the loop's time",
      at_least(0));
    v("frames", frames, "frames of a card's strip spread over the episode, besides key frames",
      within(2, 32));
    v("size", size, "side of a card's frames in px", within(32, 512));
  }
};

// Draws the card of `episode` (-1: the last one traced) of the run in `run_dir` into `png`
// (empty: RUN_DIR/cards/episode_<N>.png) and returns its path. Throws lagea::Error when the run
// has no trace of the episode or gnuplot is missing.
std::filesystem::path write_episode_card(const std::filesystem::path& run_dir, int64_t episode,
                                         std::filesystem::path png = {},
                                         const EnvFactory& make_env = make_task_env);

}  // namespace lagea::experiments
