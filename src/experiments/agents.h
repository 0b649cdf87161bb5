// The pipeline's acting and learning stage: the main SAC agent and, for relay RL, the plain agent
// that takes turns with it (RelayAgent).
#pragma once

#include <optional>
#include <span>

#include "core/rng.h"
#include "experiments/relay_agent.h"
#include "experiments/run_config.h"
#include "learn/sac.h"

namespace lagea::experiments {

class Agents {
 public:
  // `schedule`: the method's relay schedule, or null for a single agent.
  Agents(const RunConfig& config, int obs_dim, int action_dim, shaping::RelaySchedule* schedule);

  void begin_episode();
  // The exploring action at step `episode_step` of an episode: the plain agent's on its turns
  // (with noise from `rng`), else the main agent's sample.
  void act(std::span<const float> obs, int episode_step, Rng& rng, std::span<float> action);
  // The main agent's deterministic action (evaluation).
  void act_deterministic(std::span<const float> obs, std::span<float> action);
  // Starts what of the update needs no shaped reward (relay's plain agent, on its side thread);
  // `batch` must stay unchanged until update() returns.
  void begin_update(const learn::Batch& batch);
  // One update of every agent on the batch: the main one on `reward`. `second_core_free`: no
  // other work of the run (head training) goes on meanwhile, so SAC's critics may share out.
  learn::SacStats update(const learn::Batch& batch, std::span<const float> reward,
                         bool second_core_free);

  // Seconds relay's plain agent has updated on its side thread (0 without one).
  double plain_busy_s() const { return relay_ ? relay_->side_busy_s() : 0.0; }

  void save(learn::ArchiveWriter& out) const;
  void restore(const learn::ArchiveReader& in);

 private:
  learn::Sac main_;
  std::optional<RelayAgent> relay_;  // relay RL (relay, furl*)
};

}  // namespace lagea::experiments
