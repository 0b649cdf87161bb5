#include "experiments/agents.h"

#include "core/rng_streams.h"

namespace lagea::experiments {

Agents::Agents(const RunConfig& c, int obs_dim, int action_dim, shaping::RelaySchedule* schedule)
    : main_(c.sac, obs_dim, action_dim, stream_seed(c.env.seed, RngStream::kSac)) {
  if (schedule == nullptr) return;
  relay_.emplace(*schedule, c.sac, obs_dim, action_dim,
                 stream_seed(c.env.seed, RngStream::kPlainAgent), c.train.overlap_plain,
                 c.train.threads);
}

void Agents::begin_episode() {
  if (relay_) relay_->begin_episode();
}

void Agents::act(std::span<const float> obs, int episode_step, Rng& rng, std::span<float> action) {
  if (relay_ && relay_->acts_at(episode_step)) {
    relay_->act(obs, rng, action);
  } else {
    main_.act(obs, /*deterministic=*/false, action);
  }
}

void Agents::act_deterministic(std::span<const float> obs, std::span<float> action) {
  main_.act(obs, /*deterministic=*/true, action);
}

void Agents::begin_update(const learn::Batch& batch) {
  if (relay_) relay_->begin(batch);
}

learn::SacStats Agents::update(const learn::Batch& batch, std::span<const float> reward,
                               bool second_core_free) {
  return relay_ ? relay_->update(main_, batch, reward, second_core_free)
                : main_.update(batch, reward, second_core_free);
}

void Agents::save(learn::ArchiveWriter& out) const {
  main_.save(out, "agent.");
  if (relay_) relay_->save(out);
}

void Agents::restore(const learn::ArchiveReader& in) {
  main_.restore(in, "agent.");
  if (relay_) relay_->restore(in);
}

}  // namespace lagea::experiments
