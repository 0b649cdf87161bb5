// The reward methods the training loop calls (sac, liv, liv-proj, relay, furl, furl-no-goal,
// lagea; the table in methods.h lists them) behind one interface. Per episode end the loop hands
// over the episode's frame embeddings and gets per-step key-frame weights back; per update it
// hands over the SAC batch and gets the reward the critic trains on, plus statistics.
#pragma once

#include <ATen/core/Tensor.h>

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "learn/archive.h"
#include "shaping/config.h"
#include "shaping/heads.h"
#include "shaping/key_frames.h"
#include "shaping/relay.h"
#include "shaping/stats.h"

namespace lagea::shaping {

// One SAC batch of B transitions, float32 CPU tensors.
struct Batch {
  at::Tensor frame_emb_before;  // (B x Di) frame before the action
  at::Tensor frame_emb_after;   // (B x Di) frame after the action
  at::Tensor feedback_emb;      // (B x Df) the episode's reflection embedding (feedback methods)
  at::Tensor key_weight;        // (B) the step's key-frame weight w^_t (feedback methods)
  at::Tensor success;           // (B) 1 where the success test held after the action
  at::Tensor r_task;            // (B) task reward, Method::task_reward convention
  at::Tensor has_feedback;      // (B) optional 1/0; undefined means every row has feedback
};

// A finished episode of T steps.
struct Episode {
  at::Tensor frame_emb;             // (T x Di) frame after each action
  std::vector<uint8_t> success;     // (T) success test after each action
  std::vector<int> vlm_key_frames;  // step indices the VLM cited (key_frames.mode = vlm)
};

struct UpdateResult {
  at::Tensor reward;  // (B) reward for the critic
  Stats stats;
  // (B) each, named: the parts of the reward the reward probe scores besides the reward itself
  // (lagea: r_goal, r_fb and the potentials phi, psi after the action; the FuRL-style
  // baselines: vlm_score).
  std::vector<std::pair<std::string, at::Tensor>> terms;
  // This update's head training, still to run (empty when there is none); it adds its own
  // statistics. The reward above never depends on it, so a caller may run it while the agent
  // updates. It reads the batch, which must stay unchanged until it has run.
  std::function<void(Stats&)> train;
};

class Method {
 public:
  virtual ~Method() = default;
  virtual const std::string& name() const = 0;
  // The metric columns this method reports, fixed at construction.
  virtual const StatColumns& columns() const = 0;

  // Goal image embedding (Di) and instruction embedding (Dt), set once before training.
  virtual void set_goal(const at::Tensor& goal_image, const at::Tensor& instruction) = 0;
  // Bookkeeping at episode end (success EMA, stores, relay); returns the per-step weights the
  // loop stores with the episode's transitions (all 1 for methods without key frames).
  virtual KeyFrames on_episode_end(const Episode& episode) = 0;
  // The reward for the batch, with the head training on it left in UpdateResult::train.
  virtual UpdateResult begin_update(const Batch& batch, int64_t step) = 0;
  // begin_update, then its training: the whole update, in order.
  UpdateResult update(const Batch& batch, int64_t step);
  // The part of the next update's head training that reads no batch (the ranking stores' rows
  // through E_i), empty when there is none. A caller may run it before begin_update, beside the
  // reward's forward pass, and let it finish before that update's train job runs; uncalled, the
  // train job does its work. The numbers are the same either way.
  virtual std::function<void()> prepare_update() { return {}; }

  // Sparse reward of one step: +1/-1 for lagea (paper), success - 1 for the others (FuRL).
  virtual float task_reward(bool success) const { return success ? 0.0f : -1.0f; }
  // Relay schedule for relay and furl*, else nullptr.
  virtual RelaySchedule* relay() { return nullptr; }
  // Everything a resumed run needs to continue exactly (heads and their Adam, success EMA,
  // ranking stores, generators, relay schedule), as the record `key` of a checkpoint. restore
  // throws lagea::Error for a missing, foreign or mismatched record.
  virtual void save(learn::ArchiveWriter& out, const std::string& key) const = 0;
  virtual void restore(const learn::ArchiveReader& in, const std::string& key) = 0;
};

}  // namespace lagea::shaping
