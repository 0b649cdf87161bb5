#include "shaping/ranking.h"

#include <torch/torch.h>

#include <algorithm>

#include "shaping/losses.h"
#include "shaping/state_archive.h"

namespace lagea::shaping {

void EmbeddingStore::add(const at::Tensor& rows) {
  if (rows.size(0) == 0) return;
  // keep only the newest `capacity_` rows of an oversized block
  at::Tensor block = rows.size(0) > capacity_ ? rows.slice(0, rows.size(0) - capacity_) : rows;
  reserve(std::min(capacity_, size_ + block.size(0)), block);
  at::Tensor slots = (torch::arange(block.size(0)) + next_).remainder(capacity_);
  data_.index_copy_(0, slots, block.detach());
  next_ = (next_ + block.size(0)) % capacity_;
  size_ = std::min(capacity_, size_ + block.size(0));
}

void EmbeddingStore::reserve(int64_t rows, const at::Tensor& like) {
  int64_t have = data_.defined() ? data_.size(0) : 0;
  if (rows <= have) return;
  // grow by doubling: a full store is 80-160 MB, most runs never fill it
  int64_t grown = std::min(capacity_, std::max(rows, 2 * have));
  at::Tensor bigger = torch::empty({grown, like.size(1)}, like.options());
  if (have > 0) bigger.slice(0, 0, have).copy_(data_);
  data_ = bigger;
}

at::Tensor EmbeddingStore::sample(int64_t n, Rng& rng) const {
  std::vector<int64_t> index(n);
  for (auto& i : index) i = rng.integer(0, size_ - 1);
  return data_.index_select(0, torch::tensor(index, torch::kLong));
}

void EmbeddingStore::save(torch::serialize::OutputArchive& archive) const {
  // a copy: a slice would write the whole grown storage, rows never filled included
  archive.write("rows", data_.defined() ? data_.slice(0, 0, size_).clone() : torch::empty({0, 0}));
  write_number(archive, "next", static_cast<double>(next_));
}

void EmbeddingStore::load(torch::serialize::InputArchive& archive) {
  at::Tensor rows;
  archive.read("rows", rows);
  size_ = rows.size(0);
  data_ = size_ > 0 ? rows.clone() : at::Tensor();
  next_ = static_cast<int64_t>(read_number(archive, "next"));
}

Ranker::Ranker(const RankingConfig& config, bool use_goal, uint64_t seed)
    : config_(config),
      use_goal_(use_goal),
      rng_(seed),
      positives_(config.store_capacity),
      negatives_(config.store_capacity) {}

int64_t positive_path_length(const std::vector<uint8_t>& success) {
  auto first = std::find(success.begin(), success.end(), uint8_t{1});
  if (first == success.end()) return 0;
  auto end = std::find(first, success.end(), uint8_t{0});
  return end - success.begin();
}

at::Tensor positive_rows(const at::Tensor& frames, int64_t n, int lag) {
  at::Tensor step = torch::arange(n, torch::kLong);
  at::Tensor valid = step >= lag;
  at::Tensor partner = torch::where(valid, step - lag, step);
  at::Tensor path = frames.slice(0, 0, n);
  return torch::cat(
      {path, frames.index_select(0, partner), valid.to(frames.scalar_type()).unsqueeze(1)}, 1);
}

void Ranker::add_episode(const at::Tensor& frames, const std::vector<uint8_t>& success) {
  int64_t n = positive_path_length(success);
  if (n == 0) {
    negatives_.add(frames);
    return;
  }
  positives_.add(positive_rows(frames, n, config_.lag));
}

at::Tensor Ranker::loss(const ProjectionHeads& heads, const at::Tensor& z_y,
                        const at::Tensor& z_after, const at::Tensor& frames_after,
                        const at::Tensor& goal) {
  if (!has_positives()) {
    if (!use_goal_) return z_y.sum() * 0.0;
    at::Tensor dist = (frames_after - goal).norm(2, 1);
    return goal_ranking_loss(z_after.matmul(z_y), dist, config_.margin, config_.goal_margin);
  }
  StoreDraw rows = prepared_ ? *std::exchange(prepared_, std::nullopt) : draw();
  auto score = [&](const at::Tensor& x, size_t i) {
    return (rows.ahead.empty() ? heads.image(x) : heads.image(rows.ahead[i])).matmul(z_y);
  };
  at::Tensor s_pos = score(rows.path, 0);
  at::Tensor loss = margin_loss(s_pos, score(rows.lagged, 1), config_.margin, rows.valid);
  if (rows.failed.defined()) {
    loss = loss + margin_loss(s_pos, score(rows.failed, 2), config_.margin);
  }
  return loss;
}

void Ranker::prepare(const ProjectionHeads& heads) {
  if (!has_positives()) return;
  prepared_ = draw();
  for (const at::Tensor* x : {&prepared_->path, &prepared_->lagged, &prepared_->failed}) {
    if (x->defined()) prepared_->ahead.push_back(heads.image_ahead(*x));
  }
}

Ranker::StoreDraw Ranker::draw() {
  at::Tensor rows = positives_.sample(config_.sample, rng_);
  int64_t d = (rows.size(1) - 1) / 2;
  StoreDraw out{.path = rows.slice(1, 0, d),
                .lagged = rows.slice(1, d, 2 * d),
                .valid = rows.select(1, 2 * d)};
  if (negatives_.size() > 0) out.failed = negatives_.sample(config_.sample, rng_);
  return out;
}

void Ranker::save(torch::serialize::OutputArchive& archive) const {
  write_text(archive, "rng", rng_.save());
  // "positive_paths": rows of width 2 Di + 1; older checkpoints stored success frames only
  write_nested(archive, "positive_paths", [this](auto& sub) { positives_.save(sub); });
  write_nested(archive, "negatives", [this](auto& sub) { negatives_.save(sub); });
}

void Ranker::load(torch::serialize::InputArchive& archive) {
  rng_.restore(read_text(archive, "rng"));
  read_nested(archive, "positive_paths", [this](auto& sub) { positives_.load(sub); });
  read_nested(archive, "negatives", [this](auto& sub) { negatives_.load(sub); });
}

}  // namespace lagea::shaping
