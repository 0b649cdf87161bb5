#include "shaping/method_base.h"

#include <fmt/ranges.h>
#include <torch/torch.h>

#include <algorithm>
#include <sstream>

#include "core/error.h"
#include "shaping/ranking.h"
#include "shaping/state_archive.h"

namespace lagea::shaping {
namespace {

void check_shape(const at::Tensor& t, const char* field, std::vector<int64_t> shape) {
  if (!t.defined()) fail("shaping batch: '{}' is missing", field);
  if (t.sizes().vec() != shape) {
    fail("shaping batch: '{}' has shape {}, expected {}", field, fmt::join(t.sizes(), "x"),
         fmt::join(shape, "x"));
  }
}

}  // namespace

UpdateResult Method::update(const Batch& batch, int64_t step) {
  UpdateResult result = begin_update(batch, step);
  if (result.train) std::exchange(result.train, {})(result.stats);
  return result;
}

MethodBase::MethodBase(const MethodArgs& args, bool relay)
    : name_(args.name), config_(args.config), dims_(args.dims), seed_(args.seed) {
  if (relay) relay_.emplace(config_.relay, Rng::derive(seed_, kRelayStream).next_u64());
  if (config_.heads.every < 1) {
    fail("heads.every = {}: expected an integer >= 1", config_.heads.every);
  }
}

bool MethodBase::train_heads_now() {
  bool train = heads_train_next();
  ++updates_;
  return train;
}

void MethodBase::set_goal(const at::Tensor& goal_image, const at::Tensor& instruction) {
  check_shape(goal_image, "goal_image", {dims_.image});
  check_shape(instruction, "instruction", {dims_.text});
  goal_ = goal_image.to(torch::kFloat).detach();
  instruction_ = instruction.to(torch::kFloat).detach();
}

KeyFrames MethodBase::on_episode_end(const Episode& episode) {
  int hits = static_cast<int>(std::count(episode.success.begin(), episode.success.end(), 1));
  success_ema_ += config_.rho.ema_rate * ((hits > 0 ? 1.0 : 0.0) - success_ema_);
  seen_success_ = seen_success_ || hits > 0;
  if (relay_) relay_->end_episode(static_cast<int>(positive_path_length(episode.success)));
  return {{}, std::vector<float>(episode.success.size(), 1.0f)};
}

void MethodBase::check_episode(const Episode& episode) const {
  if (!goal_.defined()) fail("shaping method '{}': set_goal was not called", name_);
  check_shape(episode.frame_emb, "episode frame_emb",
              {static_cast<int64_t>(episode.success.size()), dims_.image});
}

void MethodBase::check_batch(const Batch& b, MethodInputs inputs) const {
  if (!b.r_task.defined()) fail("shaping batch: 'r_task' is missing");
  int64_t n = b.r_task.size(0);
  check_shape(b.r_task, "r_task", {n});
  check_shape(b.success, "success", {n});
  if (!inputs.frames) return;
  if (!goal_.defined()) fail("shaping method '{}': set_goal was not called", name_);
  check_shape(b.frame_emb_before, "frame_emb_before", {n, dims_.image});
  check_shape(b.frame_emb_after, "frame_emb_after", {n, dims_.image});
  if (!inputs.feedback) return;
  check_shape(b.feedback_emb, "feedback_emb", {n, dims_.feedback});
  check_shape(b.key_weight, "key_weight", {n});
  if (b.has_feedback.defined()) check_shape(b.has_feedback, "has_feedback", {n});
}

void MethodBase::save(learn::ArchiveWriter& out, const std::string& key) const {
  torch::serialize::OutputArchive archive;
  write_text(archive, "method", name_);
  write_number(archive, "success_ema", success_ema_);
  write_number(archive, "seen_success", seen_success_);
  write_number(archive, "updates", static_cast<double>(updates_));
  if (relay_) write_nested(archive, "relay", [this](auto& sub) { relay_->save(sub); });
  save_state(archive);
  std::ostringstream bytes;
  archive.save_to(bytes);
  out.put(key, bytes.view());
}

void MethodBase::restore(const learn::ArchiveReader& in, const std::string& key) {
  if (!in.has(key)) fail("the checkpoint holds no state of method '{}' (record '{}')", name_, key);
  // a foreign archive and a width mismatch both surface as c10::Error
  try {
    std::istringstream bytes(in.get(key));
    torch::serialize::InputArchive archive;
    archive.load_from(bytes);
    if (std::string saved = read_text(archive, "method"); saved != name_) {
      fail("the checkpoint holds the state of method '{}', not '{}'", saved, name_);
    }
    success_ema_ = read_number(archive, "success_ema");
    seen_success_ = read_number(archive, "seen_success") != 0;
    updates_ = static_cast<int64_t>(read_number(archive, "updates"));
    if (relay_) read_nested(archive, "relay", [this](auto& sub) { relay_->load(sub); });
    load_state(archive);
  } catch (const c10::Error& e) {
    fail("cannot read the state of method '{}' from record '{}': {}", name_, key,
         e.what_without_backtrace());
  }
}

void MethodBase::declare_fuzzy_columns() {
  FuzzyColumns c;
  c.reward_mean = columns_.add("reward_mean");
  c.success_ema = columns_.add("success_ema");
  c.vlm_score = columns_.add("vlm_score");
  c.vlm_score_std = columns_.add("vlm_score_std");
  if (relay_) c.relay_active = columns_.add("relay_active");
  fuzzy_ = c;
}

UpdateResult MethodBase::fuzzy_reward(const Batch& batch, const at::Tensor& score) const {
  LAGEA_CHECK(fuzzy_.has_value());  // declare_fuzzy_columns() in the constructor
  UpdateResult out{.stats = Stats(columns_)};
  out.reward = (batch.r_task + config_.vlm_scale * score).detach();
  out.terms = {{"vlm_score", score.detach()}};
  out.stats.set(fuzzy_->vlm_score, score.mean().item<double>());
  // the batch spread of the score is the signal the critic can use; its mean is a bias
  out.stats.set(fuzzy_->vlm_score_std, score.std(/*unbiased=*/false).item<double>());
  out.stats.set(fuzzy_->reward_mean, out.reward.mean().item<double>());
  out.stats.set(fuzzy_->success_ema, success_ema_);
  if (relay_) out.stats.set(fuzzy_->relay_active, relay_->active() ? 1.0 : 0.0);
  return out;
}

}  // namespace lagea::shaping
