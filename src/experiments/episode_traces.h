// RUN_DIR/episodes.jsonl: one line per finished training episode with what its episode card
// needs and the run's other logs do not hold: the reset seed and the actions (from which the
// environment contract replays the episode bit-identically, frames included), and the method's
// goal-similarity curve, key frames and per-step weights. Floats are base64 of little-endian
// float32 (about 16 kB an episode of 500 steps). A resumed run drops the lines of episodes its
// checkpoint had not finished.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <span>
#include <vector>

#include "shaping/key_frames.h"

namespace lagea::experiments {

struct EpisodeTrace {
  int64_t episode = 0;
  int64_t step = 0;  // env steps of the run when it ended
  uint64_t seed = 0;
  int action_dim = 0;
  std::vector<float> actions;  // (length x action_dim)
  shaping::KeyFrames key_frames;
  int length() const { return action_dim ? static_cast<int>(actions.size()) / action_dim : 0; }
  std::span<const float> action(int t) const {
    return std::span(actions).subspan(static_cast<size_t>(t) * action_dim, action_dim);
  }
};

class EpisodeTraces {
 public:
  // A new file, or with `resume_episode` >= 0 the file kept for episodes before it.
  EpisodeTraces(std::filesystem::path path, int64_t resume_episode = -1);
  void write(const EpisodeTrace& trace);

 private:
  std::filesystem::path path_;
  std::ofstream out_;
};

// The trace of `episode` in `path` (-1: the last one); throws lagea::Error naming the episodes
// the file holds when it has no such line.
EpisodeTrace read_episode_trace(const std::filesystem::path& path, int64_t episode);
// Every trace in `path`, in episode order; throws lagea::Error when the file does not exist.
std::vector<EpisodeTrace> read_episode_traces(const std::filesystem::path& path);

}  // namespace lagea::experiments
