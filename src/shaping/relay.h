// Relay RL (FuRL): within an episode, control alternates between the main agent and a plain
// sparse-reward agent every relay_freq steps; relay stops for good once enough positive frames
// (FuRL's positive paths, ranking.h) were seen. The loop owns both agents; this class only says who
// acts.
#pragma once

#include <vector>

#include "core/rng.h"
#include "shaping/config.h"

namespace torch::serialize {
class OutputArchive;
class InputArchive;
}  // namespace torch::serialize

namespace lagea::shaping {

enum class Agent { kMain, kPlain };

class RelaySchedule {
 public:
  RelaySchedule(const RelayConfig& config, uint64_t seed);

  // Draws this episode's relay_freq and flips the starting agent (main starts the first episode).
  void begin_episode();
  // Who acts at step t of the current episode; always kMain once relay has stopped.
  Agent agent_at(int step) const;
  // Counts the episode's positive frames; stops relay for good past the threshold.
  void end_episode(int positive_frames);

  bool active() const { return positives_ < config_.stop_after_positive; }
  int freq() const { return freq_; }
  int positives() const { return positives_; }
  // Std of the Gaussian noise added to the plain agent's actions.
  double noise_std() const { return config_.noise_std; }

  // Schedule position and generator, for checkpoints.
  void save(torch::serialize::OutputArchive& archive) const;
  void load(torch::serialize::InputArchive& archive);

 private:
  RelayConfig config_;
  std::vector<int> freqs_;
  Rng rng_;
  int freq_ = 0;
  int episodes_ = 0;
  bool main_first_ = true;
  int positives_ = 0;
};

}  // namespace lagea::shaping
