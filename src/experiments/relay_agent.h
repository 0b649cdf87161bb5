// Relay RL's plain agent (relay, furl, furl-no-goal; method.md): a second SAC trained on the
// sparse task reward that takes turns acting with the main agent as the method's schedule says,
// with Gaussian action noise, and updates beside the main agent on a side thread
// (train.overlap_plain) or after it: the same numbers either way. It stops updating once relay
// has stopped for good.
#pragma once

#include <cstdint>
#include <memory>
#include <span>

#include "core/rng.h"
#include "experiments/side_thread.h"
#include "learn/archive.h"
#include "learn/replay_buffer.h"
#include "learn/sac.h"
#include "shaping/relay.h"

namespace lagea::experiments {

class RelayAgent {
 public:
  // `schedule` (the method's) outlives the agent.
  RelayAgent(shaping::RelaySchedule& schedule, const learn::SacConfig& sac, int obs_dim,
             int action_dim, uint64_t seed, bool overlap, int torch_threads);

  void begin_episode() { schedule_.begin_episode(); }
  // Whether the plain agent acts at step t of the episode.
  bool acts_at(int episode_step) const;
  // The plain agent's action with the schedule's noise, clipped to [-1, 1].
  void act(std::span<const float> obs, Rng& rng, std::span<float> action);
  // Starts the plain agent's update on the batch's own sparse reward on the side thread (with
  // overlap): it needs no shaped reward, so it runs while the method computes one. `batch`
  // must stay unchanged until update() returns.
  void begin(const learn::Batch& batch);
  // Updates `main` on (batch, reward), and the plain agent unless begin() started it (or relay
  // has stopped); waits.
  // The plain agent on the side thread holds the second core, whatever `second_core_free` says.
  learn::SacStats update(learn::Sac& main, const learn::Batch& batch, std::span<const float> reward,
                         bool second_core_free);

  // Seconds the plain agent's updates have run beside the main agent's (0 in line).
  double side_busy_s() const { return side_ ? side_->busy_s() : 0.0; }

  void save(learn::ArchiveWriter& out) const { plain_.save(out, "plain."); }
  void restore(const learn::ArchiveReader& in) { plain_.restore(in, "plain."); }

 private:
  shaping::RelaySchedule& schedule_;
  learn::Sac plain_;
  std::unique_ptr<SideThread> side_;  // where plain_ updates (overlap), else none
  bool begun_ = false;                // begin() started the plain agent's update
};

}  // namespace lagea::experiments
