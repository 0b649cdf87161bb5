#include "experiments/probe_pipeline.h"

#include <torch/torch.h>

#include <algorithm>

#include "core/rng_streams.h"

namespace lagea::experiments {
namespace {

namespace fs = std::filesystem;

int64_t total_steps(const ProbeData& data) {
  int64_t rows = 0;
  for (const auto& e : data.episodes) rows += e.steps();
  return rows;
}

// Each reflection enters its rows as its episode ends (lag 0, waited for): nothing is left
// pending when the heads train or the held-out rows are scored.
DeliveryConfig probe_delivery(const DeliveryConfig& run) {
  DeliveryConfig d = run;
  d.lag = 0;
  d.wait = true;
  return d;
}

std::optional<FeedbackChannel> make_feedback(const RunConfig& c, const DeliveryConfig& delivery,
                                             const TrainEnv& env, const FrameEncoder& frames,
                                             MethodRunner& method, const fs::path& log) {
  if (!method.spec().inputs.feedback) return std::nullopt;
  fs::remove(log);
  FeedbackChannelOptions o{
      delivery,     c.feedback, c.shaping.key_frames.mode == "vlm",           frames.camera(),
      frames.dim(), log,        stream_seed(c.env.seed, RngStream::kFeedback)};
  return std::make_optional<FeedbackChannel>(o, env, method.method(), *method.texts(),
                                             env.instruction());
}

}  // namespace

ProbePipeline::ProbePipeline(const RunConfig& c, const ProbeData& data, TrainEnv& env,
                             const FrameEncoder& frames, const fs::path& log)
    : config_(c),
      data_(data),
      env_(env),
      delivery_(probe_delivery(c.delivery)),
      method_(c, env, &frames),
      feedback_(make_feedback(c, delivery_, env, frames, method_, log)),
      buffer_({data.obs_dim, data.action_dim, data.frame_dim, feedback_ ? method_.text_dim() : 0},
              total_steps(data)) {}

std::vector<int64_t> ProbePipeline::add(const ProbeEpisode& e) {
  const size_t O = data_.obs_dim, A = data_.action_dim, D = data_.frame_dim;
  const bool vlm_frames = feedback_ && feedback_->renders_frames();
  const int64_t id = episodes_++;
  if (feedback_) feedback_->reset();
  if (vlm_frames) env_.reset(e.seed);  // a VLM's frames are rendered from the replayed state
  std::vector<int64_t> rows;
  for (int t = 0; t < e.steps(); ++t) {
    auto at = [t](const std::vector<float>& v, size_t width, int offset = 0) {
      return std::span(v).subspan((t + offset) * width, width);
    };
    if (vlm_frames) env_.step(at(e.actions, A));
    if (feedback_) feedback_->record(env_, e.infos[t]);
    // the row's reward is the dense progress: no probed method reads it (their task reward
    // comes from the success flag)
    rows.push_back(buffer_.add({.obs = at(e.obs, O),
                                .action = at(e.actions, A),
                                .reward = static_cast<float>(e.progress[t]),
                                .next_obs = at(e.obs, O, 1),
                                .terminated = e.terminated[t] != 0,
                                .success = e.success[t] != 0,
                                .episode = id,
                                .step = t,
                                .frame_before = at(e.frames, D),
                                .frame_after = at(e.frames, D, 1)}));
  }
  at::Tensor after = torch::from_blob(const_cast<float*>(e.frames.data()) + D,
                                      {e.steps(), static_cast<int64_t>(D)}, torch::kFloat);
  shaping::Episode episode{after.clone(), e.success, {}};
  if (feedback_) {
    feedback_->end_episode({id, rows.front(), e.steps()}, std::move(episode), buffer_);
  } else {
    method_.method().on_episode_end(episode);
  }
  return rows;
}

void ProbePipeline::train(int updates, Rng& rng) {
  learn::Batch batch(buffer_.layout(), config_.sac.batch_size);
  std::vector<float> reward(config_.sac.batch_size);
  std::vector<double> stats(method_.columns().size());
  for (int u = 0; u < updates; ++u, ++updates_) {
    buffer_.sample(rng, batch);
    method_.begin(batch, step(), reward, stats);
    method_.finish(stats);
  }
}

MethodRunner::RewardTerms ProbePipeline::score(std::span<const int64_t> rows) {
  learn::Batch batch(buffer_.layout(), static_cast<int>(rows.size()));
  buffer_.gather(rows, batch);
  return method_.reward_terms(batch, step());
}

// After both the warm-up and align.sym_start_step, so every loss of the method runs.
int64_t ProbePipeline::step() const {
  const RunConfig& c = config_;
  return std::max(c.train.warmup, c.shaping.align.sym_start_step) + 1 +
         updates_ / c.train.updates_per_step;
}

}  // namespace lagea::experiments
