#include "experiments/relay_agent.h"

#include <algorithm>

#include "core/error.h"

namespace lagea::experiments {

RelayAgent::RelayAgent(shaping::RelaySchedule& schedule, const learn::SacConfig& sac, int obs_dim,
                       int action_dim, uint64_t seed, bool overlap, int torch_threads)
    : schedule_(schedule), plain_(sac, obs_dim, action_dim, seed) {
  if (overlap) {
    side_ =
        std::make_unique<SideThread>([torch_threads] { learn::set_torch_threads(torch_threads); });
  }
}

bool RelayAgent::acts_at(int episode_step) const {
  return schedule_.agent_at(episode_step) == shaping::Agent::kPlain;
}

void RelayAgent::act(std::span<const float> obs, Rng& rng, std::span<float> action) {
  plain_.act(obs, /*deterministic=*/false, action);
  double noise = schedule_.noise_std();
  for (auto& a : action) a = std::clamp(a + float(rng.normal(0, noise)), -1.0f, 1.0f);
}

// Once relay has stopped for good the plain agent never acts again, and nothing else reads it
// (evaluation and the logs are the main agent's), so it stops updating: the same run, without
// its ~6 ms update per env step (throughput.sh's plain_sac).
void RelayAgent::begin(const learn::Batch& batch) {
  if (!side_ || !schedule_.active()) return;
  side_->run([this, &batch] { plain_.update(batch, batch.reward, /*second_core_free=*/false); });
  begun_ = true;
}

learn::SacStats RelayAgent::update(learn::Sac& main, const learn::Batch& batch,
                                   std::span<const float> reward, bool second_core_free) {
  if (!schedule_.active()) return main.update(batch, reward, second_core_free);
  if (!side_) {
    learn::SacStats s = main.update(batch, reward, second_core_free);
    plain_.update(batch, batch.reward, second_core_free);
    return s;
  }
  LAGEA_CHECK(begun_);  // else the plain agent would miss this update
  begun_ = false;
  learn::SacStats s;
  try {
    s = main.update(batch, reward, /*second_core_free=*/false);  // the plain agent has it
  } catch (...) {
    try {
      side_->wait();
    } catch (...) {  // the main agent's error is the one to report
    }
    throw;
  }
  side_->wait();
  return s;
}

}  // namespace lagea::experiments
