// FuRL's ranking alignment of E_i and E_t on score = cos(z_t, z_y). Before the first success,
// batch frames nearer the goal image (raw L2) must score higher; afterwards, frames on a path to
// success must beat both the frame `lag` steps earlier on that path and frames of failed
// episodes, drawn from two stores (method.md "What FuRL stores").
#pragma once

#include <ATen/core/Tensor.h>

#include <optional>
#include <vector>

#include "core/rng.h"
#include "shaping/config.h"
#include "shaping/heads.h"

namespace torch::serialize {
class OutputArchive;
class InputArchive;
}  // namespace torch::serialize

namespace lagea::shaping {

// Ring buffer of embedding rows, (capacity x width), grown as rows arrive.
class EmbeddingStore {
 public:
  explicit EmbeddingStore(int64_t capacity) : capacity_(capacity) {}
  void add(const at::Tensor& rows);  // (n x width)
  int64_t size() const { return size_; }
  // n rows drawn uniformly with replacement; store must be non-empty.
  at::Tensor sample(int64_t n, Rng& rng) const;

  void save(torch::serialize::OutputArchive& archive) const;
  void load(torch::serialize::InputArchive& archive);

 private:
  void reserve(int64_t rows, const at::Tensor& like);

  int64_t capacity_;
  int64_t size_ = 0;
  int64_t next_ = 0;
  at::Tensor data_;
};

// FuRL's positive path of an episode: every step from 0 up to and including the first success,
// then the run of consecutive successes right after it. Its length; 0 without a success.
int64_t positive_path_length(const std::vector<uint8_t>& success);

// The positive-store rows of an episode's path of `n` frames: (x_t, x_{t-lag}, valid) per step t,
// width 2 Di + 1. Steps t < lag are stored but are no valid anchor: valid = 0, partner = x_t.
at::Tensor positive_rows(const at::Tensor& frames, int64_t n, int lag);

class Ranker {
 public:
  // use_goal = false is "FuRL w/o goal image": no ranking before the first success.
  Ranker(const RankingConfig& config, bool use_goal, uint64_t seed);

  // An episode with a success stores its positive path (positive_rows); every frame of an episode
  // without one goes to the negative store. Pairing here, inside one episode, avoids the
  // reference's lag-index bug.
  void add_episode(const at::Tensor& frames, const std::vector<uint8_t>& success);
  bool has_positives() const { return positives_.size() > 0; }
  int64_t positives() const { return positives_.size(); }

  // The ranking loss for the current heads, normalised as FuRL's: each hinge term summed over its
  // pairs and divided by the number of rows it draws from (batch or store sample), so pairs that
  // do not count add zeros rather than raising the others' weight. `z_after` (B x d) = norm E_i of
  // the batch's frames after the action (with gradient), `frames_after` (B x Di) and `goal` (Di)
  // raw, `z_y` (d).
  at::Tensor loss(const ProjectionHeads& heads, const at::Tensor& z_y, const at::Tensor& z_after,
                  const at::Tensor& frames_after, const at::Tensor& goal);
  // Draws the next loss()'s store rows and passes them through E_i now (ProjectionHeads::
  // image_ahead), the bulk of its work and no batch needed; loss() then builds the graph it would
  // have built, so the numbers are the same. Nothing to do before the first success.
  void prepare(const ProjectionHeads& heads);

  // Both stores and the sampling generator, for checkpoints.
  void save(torch::serialize::OutputArchive& archive) const;
  void load(torch::serialize::InputArchive& archive);

 private:
  // Rows drawn for one loss: path frames, their lagged partners (valid: 1 = a real pair) and
  // failed episodes' frames (undefined while that store is empty); with prepare(), their E_i
  // passes (path, lagged, then failed).
  struct StoreDraw {
    at::Tensor path, lagged, valid, failed;
    std::vector<ProjectionHeads::ImagePass> ahead;
  };
  StoreDraw draw();

  RankingConfig config_;
  bool use_goal_;
  Rng rng_;
  std::optional<StoreDraw> prepared_;  // by prepare(), for the next loss()
  EmbeddingStore positives_;           // positive_rows: width 2 Di + 1
  EmbeddingStore negatives_;           // width Di
};

}  // namespace lagea::shaping
