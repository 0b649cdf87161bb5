// The pipeline's shaping stage: the run's method from the table (shaping/methods.h) with its
// inputs: the instruction and goal embeddings, the replay batch as tensors, the task reward in
// the method's convention. Per update it gives the reward SAC trains on and runs the method's
// head training beside the SAC update (train.overlap_heads) or in line; the same numbers.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "encoders/embedding_cache.h"
#include "encoders/text_encoder.h"
#include "experiments/frame_encoder.h"
#include "experiments/run_config.h"
#include "experiments/side_thread.h"
#include "learn/archive.h"
#include "learn/replay_buffer.h"
#include "shaping/methods.h"

namespace lagea::experiments {

class MethodRunner {
 public:
  // `frames` is null for methods without frames; with frames, the method's goal is set from
  // `env`. Throws lagea::Error for an unknown method or a bad encoder configuration.
  MethodRunner(const RunConfig& config, const TrainEnv& env, const FrameEncoder* frames);
  ~MethodRunner();  // waits for head training still running (its error is dropped)

  const shaping::MethodSpec& spec() const { return spec_; }
  shaping::Method& method() { return *method_; }
  // The method's metric columns (metrics.csv order).
  const std::vector<std::string>& columns() const { return method_->columns().names(); }
  // Instruction and reflection texts share one cache (null for methods without frames).
  encoders::EmbeddingCache* texts() { return texts_ ? &*texts_ : nullptr; }
  int text_dim() const { return text_ ? text_->dim() : 0; }

  // The reward for `batch` (batch.size) and this update's statistics (one per column); the head
  // training starts, and `batch` must stay unchanged until finish().
  void begin(const learn::Batch& batch, int64_t step, std::span<float> reward,
             std::span<double> stats);
  // Waits for the head training and adds its statistics.
  void finish(std::span<double> stats);
  // Waits for the head training, if any runs (before its batch goes away).
  void wait();
  // Whether head training runs on the side thread now (between begin() and finish()).
  bool training_heads() const { return side_running_; }
  // Seconds the head training has run beside SAC (0 when it runs in line).
  double side_busy_s() const { return side_ ? side_->busy_s() : 0.0; }

  // The reward probe's view of a batch, without training the heads: per row "shaping" (the
  // reward minus the task reward: what the method adds), then the method's named terms; and the
  // batch's statistics, (column, value) for each column this batch reports.
  struct RewardTerms {
    std::vector<std::pair<std::string, std::vector<double>>> terms;
    std::vector<std::pair<std::string, double>> stats;
  };
  RewardTerms reward_terms(const learn::Batch& batch, int64_t step);

  void save(learn::ArchiveWriter& out) const;
  void restore(const learn::ArchiveReader& in);

 private:
  shaping::Batch tensors(const learn::Batch& batch) const;
  SideThread& side();  // started on first use
  void carry(const shaping::Stats& reported, std::span<double> stats);

  const shaping::MethodSpec& spec_;
  bool dense_task_reward_;  // env.reward = dense (sac only): r_task is the environment's reward
  bool overlap_heads_;
  int torch_threads_;
  int frame_dim_;
  std::unique_ptr<encoders::TextEncoder> text_;
  std::optional<encoders::EmbeddingCache> texts_;
  std::unique_ptr<shaping::Method> method_;
  std::unique_ptr<SideThread> side_;  // head training during the SAC update (overlap_heads)
  shaping::Stats side_stats_;         // what the side thread's training reported
  bool side_running_ = false;         // between begin() and finish()
  std::vector<double> last_stats_;    // (columns) a column not reported keeps its last value
};

}  // namespace lagea::experiments
