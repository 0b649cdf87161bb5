// Where reward shaping plugs into the training loop (issue #7). The loop calls, in order:
//   on_reset(env)                     an episode starts (e.g. render + embed the first frame)
//   on_step(env, step, before, after) after every env step: may write the frame embeddings of the
//                                     frames before/after the action into the row's extras
//   on_episode_end(episode, buffer)   after the last step: may compute key-frame weights and ask
//                                     for feedback; results go into that episode's rows through
//                                     ReplayBuffer::write_feedback at a later episode end (a
//                                     fixed point, so that runs are reproducible)
//   reward(batch, step, reward)       every update: the reward SAC trains on for the sampled
//                                     batch (may train the method's own heads on it)
// plus drain() before a checkpoint and save()/restore() for the hook's own state (including any
// state of the episode in progress: on resume the loop replays that episode in the environment
// without calling the hook again). The header is torch-free: batches are float arrays.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "experiments/run_config.h"
#include "experiments/train_env.h"
#include "learn/archive.h"
#include "learn/replay_buffer.h"

namespace lagea::shaping {
class RelaySchedule;
}

namespace lagea::experiments {

// A finished episode's place in the replay buffer.
struct EpisodeRows {
  int64_t episode = 0;    // id, counted from 0 over the run
  int64_t first_row = 0;  // buffer row of step 0; later steps follow in ring order
  int length = 0;
  bool success_any = false;
  bool success_final = false;
};

class ShapingHook {
 public:
  virtual ~ShapingHook() = default;
  virtual const std::string& method() const = 0;

  // Extras every replay row needs (0 = none), asked once before the buffer is built.
  virtual int frame_dim() const { return 0; }
  virtual int feedback_dim() const { return 0; }
  // Names of the scalars reward() reports, in a fixed order: they become metrics.csv columns.
  virtual std::vector<std::string> stat_names() const { return {}; }

  virtual void on_reset(TrainEnv& /*env*/) {}
  // `frame_before` / `frame_after` are (frame_dim) spans to fill; empty when frame_dim() is 0.
  virtual void on_step(TrainEnv& /*env*/, const EnvStep& /*step*/,
                       std::span<float> /*frame_before*/, std::span<float> /*frame_after*/) {}
  virtual void on_episode_end(const EpisodeRows& /*episode*/, learn::ReplayBuffer& /*buffer*/) {}
  virtual void drain(learn::ReplayBuffer& /*buffer*/) {}

  // Fills `reward` (batch.size) and `stats` (one value per stat_names() entry). It may leave
  // work on the batch running (head training), so the batch stays unchanged until
  // after_update().
  virtual void reward(const learn::Batch& batch, int64_t step, std::span<float> reward,
                      std::span<double> stats) = 0;
  // After the agent's update: waits for what reward() left running and adds its statistics.
  virtual void after_update(std::span<double> /*stats*/) {}

  // Relay RL (relay, furl, furl-no-goal): who acts at each step of the episode, begun by
  // on_reset; nullptr when a single agent acts.
  virtual shaping::RelaySchedule* relay() { return nullptr; }

  virtual void save(learn::ArchiveWriter& /*out*/) const {}
  virtual void restore(const learn::ArchiveReader& /*in*/) {}
};

// Method `sac`: no shaping. SAC trains on the environment's own reward, which is the sparse
// success - 1 of the reference by default (env.reward = sparse) or the dense oracle.
class SparseRewardHook final : public ShapingHook {
 public:
  const std::string& method() const override;
  void reward(const learn::Batch& batch, int64_t step, std::span<float> reward,
              std::span<double> stats) override;
};

// The methods the loop knows; throws lagea::Error naming the choices for any other name.
std::unique_ptr<ShapingHook> make_hook(const std::string& method);
// Every method: sac without shaping, the others through MethodHook (feedback.jsonl in run_dir).
std::unique_ptr<ShapingHook> make_hook(const RunConfig& config,
                                       const std::filesystem::path& run_dir);
const std::vector<std::string>& hook_methods();

}  // namespace lagea::experiments
