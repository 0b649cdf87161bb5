// One probed variant's training pipeline (the reward probe's, experiments/reward_probe.h): the
// method with its inputs, its feedback channel and its replay rows, fed recorded episodes
// instead of a live environment.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>

#include "core/rng.h"
#include "experiments/feedback_channel.h"
#include "experiments/method_runner.h"
#include "experiments/reward_probe.h"

namespace lagea::experiments {

class ProbePipeline {
 public:
  // Reflections are logged to `log` (replaced). `config` must be a method with frames.
  ProbePipeline(const RunConfig& config, const ProbeData& data, TrainEnv& env,
                const FrameEncoder& frames, const std::filesystem::path& log);

  // The episode's rows through the loop's stages: replay rows, then at its end the reflection
  // and key-frame weights (feedback methods) or the method's episode bookkeeping. Returns its
  // rows.
  std::vector<int64_t> add(const ProbeEpisode& episode);
  // `updates` head updates, as the loop trains the heads, on batches sampled from the rows so far.
  void train(int updates, Rng& rng);
  // The method's state (heads, stores, statistics) as a training run's checkpoint holds it.
  void restore(const learn::ArchiveReader& checkpoint) { method_.restore(checkpoint); }
  // The method's reward terms on `rows` as one batch, the heads as they are now.
  MethodRunner::RewardTerms score(std::span<const int64_t> rows);

 private:
  int64_t step() const;  // the env step the next update counts as

  const RunConfig& config_;
  const ProbeData& data_;
  TrainEnv& env_;
  DeliveryConfig delivery_;
  MethodRunner method_;
  std::optional<FeedbackChannel> feedback_;
  learn::ReplayBuffer buffer_;
  int64_t episodes_ = 0;
  int64_t updates_ = 0;
};

}  // namespace lagea::experiments
