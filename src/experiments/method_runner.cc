#include "experiments/method_runner.h"

#include <torch/torch.h>

#include <cmath>

#include "core/error.h"
#include "core/rng_streams.h"
#include "learn/sac.h"

namespace lagea::experiments {
namespace {

// A float32 tensor over `values` without a copy; the methods only read their batch.
at::Tensor view(const std::vector<float>& values, std::vector<int64_t> shape) {
  return torch::from_blob(const_cast<float*>(values.data()), shape, torch::kFloat);
}

std::vector<double> doubles(const at::Tensor& t) {
  at::Tensor d = t.detach().contiguous().to(torch::kDouble);
  return {d.data_ptr<double>(), d.data_ptr<double>() + d.numel()};
}

}  // namespace

MethodRunner::MethodRunner(const RunConfig& c, const TrainEnv& env, const FrameEncoder* frames)
    : spec_(shaping::find_method(c.train.method)),
      dense_task_reward_(c.env.reward == "dense"),
      overlap_heads_(c.train.overlap_heads),
      torch_threads_(c.train.threads),
      frame_dim_(frames ? frames->dim() : 0) {
  if (frames) {
    text_ = encoders::make_text_encoder(c.text_encoder);
    texts_.emplace(text_.get(), nullptr);
  }
  shaping::Dims dims{frame_dim_, text_dim(), text_dim()};
  uint64_t seed = stream_seed(c.env.seed, RngStream::kMethod);
  method_ = shaping::make_method(spec_.name, c.shaping, dims, seed);
  last_stats_.assign(columns().size(), NAN);
  if (!frames) return;
  std::vector<float> goal = frames->goal(env);
  std::string instruction = env.instruction();
  encoders::Embeddings t = texts_->text(std::span(&instruction, 1));
  method_->set_goal(view(goal, {frame_dim_}).clone(), view(t.values, {t.dim}).clone());
}

MethodRunner::~MethodRunner() = default;

void MethodRunner::begin(const learn::Batch& batch, int64_t step, std::span<float> reward,
                         std::span<double> stats) {
  wait();
  // in line: the whole update; overlapped: the head training's batch-free part beside the
  // reward's forward pass, then the rest of it on side_ while SAC updates
  if (overlap_heads_) {
    if (auto prepare = method_->prepare_update()) {
      side().run(std::move(prepare));
      side_running_ = true;
    }
  }
  shaping::Batch b = tensors(batch);
  shaping::UpdateResult r =
      overlap_heads_ ? method_->begin_update(b, step) : method_->update(b, step);
  at::Tensor out = r.reward.contiguous().to(torch::kFloat);
  LAGEA_CHECK(out.numel() == static_cast<int64_t>(reward.size()));
  std::copy(out.data_ptr<float>(), out.data_ptr<float>() + out.numel(), reward.begin());
  carry(r.stats, stats);
  if (!r.train) return wait();
  side_stats_ = shaping::Stats(method_->columns());
  side().run([this, train = std::move(r.train)] { train(side_stats_); });
  side_running_ = true;
}

SideThread& MethodRunner::side() {
  if (!side_) {
    side_ = std::make_unique<SideThread>([n = torch_threads_] { learn::set_torch_threads(n); });
  }
  return *side_;
}

void MethodRunner::finish(std::span<double> stats) {
  if (!side_running_) return;
  wait();
  carry(side_stats_, stats);
}

void MethodRunner::wait() {
  if (!side_running_) return;
  side_running_ = false;
  side_->wait();
}

// A column missing from this update keeps its last value (NaN if never reported).
void MethodRunner::carry(const shaping::Stats& reported, std::span<double> stats) {
  std::span<const double> values = reported.values();
  for (size_t i = 0; i < last_stats_.size(); ++i) {
    if (!std::isnan(values[i])) last_stats_[i] = values[i];
    stats[i] = last_stats_[i];
  }
}

shaping::Batch MethodRunner::tensors(const learn::Batch& batch) const {
  int64_t n = batch.size;
  shaping::Batch b;
  b.success = view(batch.success, {n});
  b.r_task = dense_task_reward_ ? view(batch.reward, {n})
                                : torch::where(b.success > 0.5, method_->task_reward(true),
                                               method_->task_reward(false));
  if (!spec_.inputs.frames) return b;
  b.frame_emb_before = view(batch.frame_before, {n, frame_dim_});
  b.frame_emb_after = view(batch.frame_after, {n, frame_dim_});
  if (!spec_.inputs.feedback) return b;
  b.feedback_emb = view(batch.feedback, {n, text_dim()});
  b.key_weight = view(batch.key_weight, {n});
  // a row's feedback is all zeros until its episode's reflection arrived
  b.has_feedback = (b.feedback_emb.abs().sum(1) > 0).to(torch::kFloat);
  return b;
}

MethodRunner::RewardTerms MethodRunner::reward_terms(const learn::Batch& batch, int64_t step) {
  wait();
  shaping::Batch b = tensors(batch);
  shaping::UpdateResult r = method_->begin_update(b, step);  // r.train is dropped: no head step
  RewardTerms out;
  out.terms.emplace_back("shaping", doubles(r.reward - b.r_task));
  for (const auto& [name, term] : r.terms) out.terms.emplace_back(name, doubles(term));
  for (size_t i = 0; i < columns().size(); ++i) {
    if (!std::isnan(r.stats.values()[i])) out.stats.emplace_back(columns()[i], r.stats.values()[i]);
  }
  return out;
}

void MethodRunner::save(learn::ArchiveWriter& out) const {
  LAGEA_CHECK(!side_running_);  // the trainer saves between updates
  method_->save(out, "method.state");
  out.put_vector("method.last_stats", last_stats_);
}

void MethodRunner::restore(const learn::ArchiveReader& in) {
  method_->restore(in, "method.state");
  last_stats_ = in.get_vector<double>("method.last_stats");
  if (last_stats_.size() != columns().size()) {
    fail("checkpoint holds {} statistics of method '{}', which reports {}", last_stats_.size(),
         spec_.name, columns().size());
  }
}

}  // namespace lagea::experiments
