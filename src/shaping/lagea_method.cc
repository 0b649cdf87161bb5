// LaGEA (paper Algorithm 1): key-frame weights per episode; per update, head alignment
// (L_bce + L_nce, then L_sym, plus FuRL's ranking for E_t) and the shaped reward from the same
// forward pass of the heads.
#include <torch/torch.h>

#include <optional>

#include "shaping/losses.h"
#include "shaping/method_base.h"
#include "shaping/ranking.h"
#include "shaping/reward.h"
#include "shaping/state_archive.h"

namespace lagea::shaping {
namespace {

double mean_where(const at::Tensor& x, const at::Tensor& mask) {
  return x.masked_select(mask).mean().item<double>();
}

class Lagea : public MethodBase {
 public:
  explicit Lagea(const MethodArgs& args)
      : MethodBase(args, args.config.relay.enabled),
        heads_(dims_, config_.heads, Rng::derive(seed_, kHeadStream).next_u64()),
        key_rng_(Rng::derive(seed_, kKeyFrameStream)),
        col_(declare(columns_, config_.ranking.enabled, relay_.has_value())) {
    if (config_.ranking.enabled) {
      ranker_.emplace(config_.ranking, true, Rng::derive(seed_, kRankStream).next_u64());
    }
  }

  float task_reward(bool success) const override { return success ? 1.0f : -1.0f; }

  KeyFrames on_episode_end(const Episode& episode) override {
    check_episode(episode);
    MethodBase::on_episode_end(episode);
    if (ranker_) ranker_->add_episode(episode.frame_emb, episode.success);
    std::vector<float> s = goal_similarity(episode.frame_emb);
    return episode_key_frames(s, config_.key_frames, key_rng_, episode.vlm_key_frames);
  }

  std::function<void()> prepare_update() override {
    if (!ranker_ || !ranker_->has_positives() || !heads_train_next()) return {};
    return [this] { ranker_->prepare(heads_); };
  }

  UpdateResult begin_update(const Batch& batch, int64_t step) override {
    check_batch(batch, {.frames = true, .feedback = true});
    at::Tensor has_fb = batch.has_feedback.defined() ? batch.has_feedback.to(torch::kFloat)
                                                     : torch::ones_like(batch.r_task);
    const bool train = train_heads_now();
    ShapedInputs in = project(batch, has_fb, train);
    UpdateResult out{.stats = Stats(columns_)};
    {
      torch::NoGradGuard no_grad;
      ShapedInputs seen = in;
      for (auto* z : {&seen.z_before, &seen.z_after, &seen.z_f, &seen.z_y, &seen.z_g}) {
        *z = z->detach();
      }
      ShapedReward r = shaped_reward(seen, success_ema_, config_.reward, config_.rho);
      add_reward_stats(r, seen, batch, has_fb, out.stats);
      out.reward = r.reward;
      // phi_delta: r_goal's difference before its tanh (the probe's potential-based reference)
      out.terms = {
          {"r_goal", r.r_goal},
          {"r_fb", r.r_fb},
          {"phi", r.phi_after},
          {"psi", r.psi_after},
          {"phi_delta", potential_delta_arg(r.phi_before, r.phi_after, config_.reward.gamma, 1.0)}};
    }
    if (train) {
      out.train = [this, batch, in, step](Stats& stats) { train_heads(batch, in, step, stats); };
    }
    return out;
  }

 private:
  void save_state(torch::serialize::OutputArchive& archive) const override {
    write_nested(archive, "heads", [this](auto& sub) { heads_.save(sub); });
    if (ranker_) write_nested(archive, "ranker", [this](auto& sub) { ranker_->save(sub); });
    write_text(archive, "key_rng", key_rng_.save());
  }
  void load_state(torch::serialize::InputArchive& archive) override {
    read_nested(archive, "heads", [this](auto& sub) { heads_.load(sub); });
    if (ranker_) read_nested(archive, "ranker", [this](auto& sub) { ranker_->load(sub); });
    key_rng_.restore(read_text(archive, "key_rng"));
  }

  // s_t = cos(x_t, g) on raw embeddings, or in E_i space (key_frames.space = projected).
  std::vector<float> goal_similarity(const at::Tensor& frames) const {
    torch::NoGradGuard no_grad;
    at::Tensor s = config_.key_frames.space == "projected"
                       ? heads_.image(frames).matmul(heads_.image(goal_))
                       : torch::cosine_similarity(frames, goal_.unsqueeze(0), 1);
    s = s.contiguous().to(torch::kFloat);
    return {s.data_ptr<float>(), s.data_ptr<float>() + s.numel()};
  }

  // The batch in head space. The head update and the shaped reward share this one forward
  // pass, so the reward sees the heads as they were before this update's Adam step (one Adam
  // step of lr 1e-4 apart), which saves a second pass of the batch through E_i and E_f.
  // Only the rows the alignment losses use carry gradients.
  ShapedInputs project(const Batch& b, const at::Tensor& has_fb, bool train) const {
    std::optional<torch::NoGradGuard> no_grad;
    if (!train) no_grad.emplace();
    at::Tensor z_before;
    {
      torch::NoGradGuard before_is_never_trained;
      z_before = heads_.image(b.frame_emb_before);
    }
    return {z_before,
            heads_.image(b.frame_emb_after),
            heads_.feedback(b.feedback_emb),
            heads_.text(instruction_),
            heads_.image(goal_),
            b.key_weight,
            has_fb,
            b.r_task};
  }

  void train_heads(const Batch& b, const ShapedInputs& in, int64_t step, Stats& stats) {
    const AlignConfig& a = config_.align;
    const at::Tensor &z = in.z_after, &z_f = in.z_f, &z_g = in.z_g;
    at::Tensor y = b.success.to(torch::kFloat);
    at::Tensor u = row_weights(b.key_weight, z, z_g, a.u_clip) * in.has_feedback;
    at::Tensor bce = bce_loss(feedback_potential(z, z_f), y, u, a.tau_bce);
    at::Tensor nce = nce_loss(z_f, z, y, u, a.tau_nce);
    at::Tensor loss = a.lambda_bce * bce + a.lambda_nce * nce;
    stats.set(col_.loss_bce, bce.item<double>());
    stats.set(col_.loss_nce, nce.item<double>());
    // L_sym over the rows with feedback only: the others all carry the same E_f(0)
    at::Tensor fb_rows = (in.has_feedback > 0.5).nonzero().squeeze(1);
    if (step >= a.sym_start_step && seen_success_ && fb_rows.size(0) >= 2) {
      at::Tensor proximity = ((z.matmul(z_g) + 1.0) / 2.0).detach();
      at::Tensor w = b.key_weight * (0.5 + 0.5 * y) * proximity;
      SymLoss sym = sym_loss(z.index_select(0, fb_rows), z_f.index_select(0, fb_rows),
                             w.index_select(0, fb_rows), a);
      loss = loss + sym.total;
      stats.set(col_.loss_sym, sym.total.item<double>());
    }
    if (ranker_) {
      at::Tensor rank = ranker_->loss(heads_, in.z_y, z, b.frame_emb_after, goal_);
      loss = loss + rank;
      stats.set(col_.loss_ranking, rank.item<double>());
    }
    heads_.step(loss);
  }

  void add_reward_stats(const ShapedReward& r, const ShapedInputs& in, const Batch& b,
                        const at::Tensor& has_fb, Stats& stats) const {
    stats.set(col_.r_goal, r.r_goal.mean().item<double>());
    stats.set(col_.r_fb, r.r_fb.mean().item<double>());
    stats.set(col_.alpha_fb, r.alpha.mean().item<double>());
    stats.set(col_.r_tilde, r.r_tilde.mean().item<double>());
    stats.set(col_.rho, r.rho);
    stats.set(col_.progress, r.progress);
    stats.set(col_.success_ema, success_ema_);
    stats.set(col_.reward_mean, r.reward.mean().item<double>());
    if (relay_) stats.set(col_.relay_active, relay_->active() ? 1.0 : 0.0);
    auto signal = named(signal_stats(in, r, config_.reward));
    for (size_t i = 0; i < signal.size(); ++i) stats.set(col_.signal[i], signal[i].second);
    // the paper's discrimination gap: mean <z_t, z_f> on success rows minus on failure rows
    const at::Tensor& psi = r.psi_after;
    at::Tensor fb = has_fb > 0.5, win = (b.success > 0.5).logical_and(fb);
    at::Tensor lose = (b.success <= 0.5).logical_and(fb);
    if (win.any().item<bool>() && lose.any().item<bool>()) {
      stats.set(col_.discrimination_gap, mean_where(psi, win) - mean_where(psi, lose));
    }
  }

  // The metric columns, in metrics.csv order ("alpha_fb": SAC's temperature owns "alpha").
  struct Columns {
    Column reward_mean, r_goal, r_fb, alpha_fb, r_tilde, rho, progress, success_ema, loss_bce,
        loss_nce, loss_sym, loss_ranking = -1, discrimination_gap, relay_active = -1;
    std::vector<Column> signal;  // signal_stats, in named() order
  };
  static Columns declare(StatColumns& c, bool ranking, bool relay) {
    Columns k;
    k.reward_mean = c.add("reward_mean"), k.r_goal = c.add("r_goal"), k.r_fb = c.add("r_fb");
    k.alpha_fb = c.add("alpha_fb"), k.r_tilde = c.add("r_tilde"), k.rho = c.add("rho");
    k.progress = c.add("progress"), k.success_ema = c.add("success_ema");
    k.loss_bce = c.add("loss_bce"), k.loss_nce = c.add("loss_nce"), k.loss_sym = c.add("loss_sym");
    if (ranking) k.loss_ranking = c.add("loss_ranking");
    k.discrimination_gap = c.add("discrimination_gap");
    if (relay) k.relay_active = c.add("relay_active");
    for (const auto& [name, value] : named(SignalStats{})) k.signal.push_back(c.add(name));
    return k;
  }

  ProjectionHeads heads_;
  std::optional<Ranker> ranker_;
  Rng key_rng_;
  Columns col_;
};

}  // namespace

std::unique_ptr<Method> make_lagea(const MethodArgs& args) { return std::make_unique<Lagea>(args); }

}  // namespace lagea::shaping
