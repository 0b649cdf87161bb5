// FuRL (and furl-no-goal, without the goal image's ranking): projection heads aligned by ranking,
// reward r_task + vlm_scale * cos(z_t, z_y), relay RL. The reward reuses the ranking update's
// forward pass (the heads before this update's step).
#include <torch/torch.h>

#include <optional>

#include "shaping/method_base.h"
#include "shaping/ranking.h"
#include "shaping/state_archive.h"

namespace lagea::shaping {
namespace {

class Furl : public MethodBase {
 public:
  Furl(const MethodArgs& args, bool use_goal)
      : MethodBase(args, true),
        heads_(dims_, config_.heads, Rng::derive(seed_, kHeadStream).next_u64()),
        ranker_(config_.ranking, use_goal, Rng::derive(seed_, kRankStream).next_u64()) {
    declare_fuzzy_columns();
    loss_ranking_ = columns_.add("loss_ranking");
    positives_ = columns_.add("positives");
  }

  KeyFrames on_episode_end(const Episode& episode) override {
    check_episode(episode);
    ranker_.add_episode(episode.frame_emb, episode.success);
    return MethodBase::on_episode_end(episode);
  }

  std::function<void()> prepare_update() override {
    if (!ranker_.has_positives() || !heads_train_next()) return {};
    return [this] { ranker_.prepare(heads_); };
  }

  UpdateResult begin_update(const Batch& batch, int64_t) override {
    check_batch(batch, {.frames = true});
    const bool train = train_heads_now();
    // one forward pass for the ranking update and the reward (the heads before this Adam step)
    std::optional<torch::NoGradGuard> no_grad;
    if (!train) no_grad.emplace();
    at::Tensor z_y = heads_.text(instruction_), z = heads_.image(batch.frame_emb_after);
    UpdateResult out = fuzzy_reward(batch, z.detach().matmul(z_y.detach()));
    out.stats.set(positives_, static_cast<double>(ranker_.positives()));
    if (train) {
      out.train = [this, z_y, z, frames = batch.frame_emb_after](Stats& stats) {
        at::Tensor loss = ranker_.loss(heads_, z_y, z, frames, goal_);
        heads_.step(loss);
        stats.set(loss_ranking_, loss.item<double>());
      };
    }
    return out;
  }

 private:
  void save_state(torch::serialize::OutputArchive& archive) const override {
    write_nested(archive, "heads", [this](auto& sub) { heads_.save(sub); });
    write_nested(archive, "ranker", [this](auto& sub) { ranker_.save(sub); });
  }
  void load_state(torch::serialize::InputArchive& archive) override {
    read_nested(archive, "heads", [this](auto& sub) { heads_.load(sub); });
    read_nested(archive, "ranker", [this](auto& sub) { ranker_.load(sub); });
  }

  ProjectionHeads heads_;
  Ranker ranker_;
  Column loss_ranking_, positives_;
};

}  // namespace

std::unique_ptr<Method> make_furl(const MethodArgs& args) {
  return std::make_unique<Furl>(args, true);
}

std::unique_ptr<Method> make_furl_no_goal(const MethodArgs& args) {
  return std::make_unique<Furl>(args, false);
}

}  // namespace lagea::shaping
