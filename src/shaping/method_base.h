// Parts every method shares (internal to the shaping library): goal and instruction, success
// EMA, optional relay schedule, batch checks, the metric columns, checkpoint records, and the
// "fuzzy" reward r_task + scale * score of the FuRL-style baselines.
#pragma once

#include <torch/serialize/archive.h>

#include <optional>

#include "shaping/methods.h"

namespace lagea::shaping {

// Sub-stream ids of Rng::derive(seed, ...), one per component.
constexpr uint64_t kRelayStream = 1;
constexpr uint64_t kHeadStream = 2;
constexpr uint64_t kRankStream = 3;
constexpr uint64_t kKeyFrameStream = 4;

class MethodBase : public Method {
 public:
  // `relay`: the method hands control to a plain agent (relay RL).
  MethodBase(const MethodArgs& args, bool relay);

  const std::string& name() const override { return name_; }
  const StatColumns& columns() const override { return columns_; }
  void set_goal(const at::Tensor& goal_image, const at::Tensor& instruction) override;
  // Updates the success EMA and relay; uniform weights.
  KeyFrames on_episode_end(const Episode& episode) override;
  RelaySchedule* relay() override { return relay_ ? &*relay_ : nullptr; }
  // The shared state below plus save_state(); final, so every method's record has one layout.
  void save(learn::ArchiveWriter& out, const std::string& key) const final;
  void restore(const learn::ArchiveReader& in, const std::string& key) final;

 protected:
  // Throws lagea::Error naming the field whose shape does not match B or the encoder widths;
  // checks the frame fields when `frames`, the feedback fields when `feedback`.
  void check_batch(const Batch& batch, MethodInputs inputs) const;
  // Throws lagea::Error unless frame_emb is (T x Di) for the T success flags.
  void check_episode(const Episode& episode) const;
  // Whether this update trains the heads (heads.train, every heads.every-th call); counts calls.
  bool train_heads_now();
  // What the next train_heads_now() will say.
  bool heads_train_next() const {
    return config_.heads.train && updates_ % config_.heads.every == 0;
  }
  // Declares the columns fuzzy_reward() reports; call once from the constructor.
  void declare_fuzzy_columns();
  // r = r_task + vlm_scale * score, with its statistics.
  UpdateResult fuzzy_reward(const Batch& batch, const at::Tensor& score) const;
  // A method's own state (heads, stores, generators) inside its checkpoint record.
  virtual void save_state(torch::serialize::OutputArchive& /*archive*/) const {}
  virtual void load_state(torch::serialize::InputArchive& /*archive*/) {}

  std::string name_;
  ShapingConfig config_;
  Dims dims_;
  uint64_t seed_;
  StatColumns columns_;
  at::Tensor goal_;         // (Di) raw goal image embedding
  at::Tensor instruction_;  // (Dt) raw instruction embedding
  double success_ema_ = 0.0;
  bool seen_success_ = false;
  int64_t updates_ = 0;
  std::optional<RelaySchedule> relay_;

 private:
  struct FuzzyColumns {
    Column reward_mean, success_ema, vlm_score, vlm_score_std, relay_active = -1;
  };
  std::optional<FuzzyColumns> fuzzy_;
};

}  // namespace lagea::shaping
