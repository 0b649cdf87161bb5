#include "experiments/trainer.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>
#include <optional>

#include "core/error.h"
#include "experiments/plot.h"
#include "experiments/progress.h"
#include "experiments/side_thread.h"
#include "experiments/stop_signals.h"
#include "experiments/trainer_state.h"
#include "learn/sac.h"
#include "shaping/relay.h"

namespace lagea::experiments {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Sub-streams of the run seed.
constexpr uint64_t kLoopStream = 0, kSacStream = 1, kEvalStream = 2, kPlainStream = 3;

std::vector<std::string> metrics_header(const ShapingHook& hook) {
  std::vector<std::string> h = {"step",   "episode",     "return",     "success",    "success_any",
                                "length", "critic_loss", "actor_loss", "alpha_loss", "alpha",
                                "q",      "entropy",     "sps"};
  for (const auto& name : hook.stat_names()) h.push_back(name);
  return h;
}

const std::vector<std::string> kEvalHeader = {"step",        "episodes", "success",
                                              "success_any", "return",   "wall_s"};

class Trainer {
 public:
  explicit Trainer(TrainOptions& o)
      : options_(o),
        config_(o.config),
        dir_{o.run_dir},
        seed_(static_cast<uint64_t>(config_.env.seed)),
        hook_(o.make_hook ? o.make_hook(config_) : make_hook(config_, o.run_dir)),
        env_(o.make_env(config_.env)),
        layout_{env_->obs_dim(), env_->action_dim(), hook_->frame_dim(), hook_->feedback_dim()},
        buffer_(layout_, config_.replay.capacity),
        batch_(layout_, config_.sac.batch_size),
        reward_(config_.sac.batch_size),
        stats_(hook_->stat_names().size()),
        frame_before_(layout_.frame_dim),
        frame_after_(layout_.frame_dim),
        action_(layout_.action_dim),
        sac_(config_.sac, layout_.obs_dim, layout_.action_dim,
             Rng::derive(seed_, kSacStream).next_u64()),
        rng_(Rng::derive(seed_, kLoopStream)),
        progress_(o.out, config_.train.steps) {
    state_.episode_stats.assign(stats_.size(), 0.0);
    // relay RL: a plain sparse-reward agent takes turns with the main one (method.md)
    if (hook_->relay() != nullptr) {
      plain_.emplace(config_.sac, layout_.obs_dim, layout_.action_dim,
                     Rng::derive(seed_, kPlainStream).next_u64());
      if (config_.train.overlap_plain) {
        plain_side_ = std::make_unique<SideThread>(
            [n = config_.train.threads] { learn::set_torch_threads(n); });
      }
    }
  }

  TrainResult run() {
    fs::create_directories(dir_.checkpoints());
    if (options_.resume) {
      resume();
    } else {
      write_file_atomic(dir_.config(), to_toml(config_));
      metrics_ = std::make_unique<CsvLog>(dir_.metrics(), metrics_header(*hook_));
      eval_log_ = std::make_unique<CsvLog>(dir_.eval(), kEvalHeader);
      start_episode();
    }
    resumed_from_ = state_.step;
    StopSignals stop;  // a stop request checkpoints and returns at the next step
    session_start_ = episode_start_ = Clock::now();
    while (state_.step < config_.train.steps && !stop.requested()) step();
    bool interrupted = stop.requested();
    // checkpoint first: the closing evaluation is a report, so a resumed run must not see it
    checkpoint();
    if (!interrupted && state_.last_eval_step != state_.step) evaluate_now();
    progress_.finish();
    TrainResult result = result_of(interrupted);
    write_file_atomic(dir_.summary(), summary_json(result, config_));
    plot_run(dir_.root, dir_.curve());
    return result;
  }

 private:
  // ------------------------------------------------------------------ one env step
  void step() {
    bool random = state_.step < config_.train.warmup;
    if (random) {
      for (auto& a : action_) a = static_cast<float>(rng_.uniform(-1, 1));
    } else if (plain_acts()) {
      plain_->act(obs_, /*deterministic=*/false, action_);
      double noise = hook_->relay()->noise_std();
      for (auto& a : action_) a = std::clamp(a + float(rng_.normal(0, noise)), -1.0f, 1.0f);
    } else {
      sac_.act(obs_, /*deterministic=*/false, action_);
    }
    EnvStep s = env_->step(action_);
    episode_actions_.insert(episode_actions_.end(), action_.begin(), action_.end());
    hook_->on_step(*env_, s, frame_before_, frame_after_);
    int64_t row = buffer_.add({.obs = obs_,
                               .action = action_,
                               .reward = s.reward,
                               .next_obs = s.obs,
                               .terminated = s.terminated,
                               .success = s.success,
                               .episode = state_.episode,
                               .step = state_.episode_step,
                               .frame_before = frame_before_,
                               .frame_after = frame_after_});
    if (state_.episode_step == 0) state_.episode_first_row = row;
    state_.episode_return += s.reward;
    state_.success_any = state_.success_any || s.success;
    ++state_.episode_step;
    ++state_.step;
    if (!random) update();
    if (s.terminated || s.truncated) {
      end_episode(s.success);
    } else {
      obs_ = std::move(s.obs);
    }
    if (state_.step % config_.eval.every == 0) evaluate_now();
    if (state_.step % config_.train.checkpoint_every == 0) checkpoint();
    progress_.update(state_.step);
  }

  void update() {
    for (int u = 0; u < config_.train.updates_per_step; ++u) {
      buffer_.sample(rng_, batch_);
      hook_->reward(batch_, state_.step, reward_, stats_);
      learn::SacStats s;
      try {
        s = update_agents();
      } catch (...) {
        hook_->after_update(stats_);  // the hook's work on batch_ ends before batch_ can
        throw;
      }
      hook_->after_update(stats_);
      auto& sum = state_.episode_losses;
      sum[0] += s.critic_loss, sum[1] += s.actor_loss, sum[2] += s.alpha_loss;
      sum[3] += s.alpha, sum[4] += s.q_mean, sum[5] += s.entropy;
      for (size_t i = 0; i < stats_.size(); ++i) state_.episode_stats[i] += stats_[i];
      ++state_.episode_updates;
    }
  }

  // The main agent on this thread; the relay's plain agent (sparse reward) beside it on
  // plain_side_ (train.overlap_plain), or after it.
  learn::SacStats update_agents() {
    if (!plain_side_) {
      learn::SacStats s = sac_.update(batch_, reward_);
      if (plain_) plain_->update(batch_, batch_.reward);
      return s;
    }
    plain_side_->run([this] { plain_->update(batch_, batch_.reward); });
    learn::SacStats s;
    try {
      s = sac_.update(batch_, reward_);
    } catch (...) {
      try {
        plain_side_->wait();
      } catch (...) {  // the main agent's error is the one to report
      }
      throw;
    }
    plain_side_->wait();
    return s;
  }

  void end_episode(bool success_final) {
    hook_->on_episode_end({state_.episode, state_.episode_first_row, state_.episode_step,
                           state_.success_any, success_final},
                          buffer_);
    double seconds = std::chrono::duration<double>(Clock::now() - episode_start_).count();
    double n = std::max<int64_t>(state_.episode_updates, 1);
    std::vector<double> row = {double(state_.step),        double(state_.episode),
                               state_.episode_return,      double(success_final),
                               double(state_.success_any), double(state_.episode_step)};
    for (double sum : state_.episode_losses) row.push_back(state_.episode_updates ? sum / n : NAN);
    row.push_back(state_.episode_step / std::max(seconds, 1e-9));
    for (double sum : state_.episode_stats) row.push_back(state_.episode_updates ? sum / n : NAN);
    metrics_->row(row);
    progress_.episode(success_final);
    ++state_.episode;
    start_episode();
  }

  void start_episode() {
    state_.episode_seed = rng_.next_u64();
    state_.episode_step = 0;
    state_.episode_return = 0;
    state_.success_any = false;
    state_.episode_updates = 0;
    state_.episode_losses.fill(0.0);
    std::fill(state_.episode_stats.begin(), state_.episode_stats.end(), 0.0);
    episode_actions_.clear();
    obs_ = env_->reset(state_.episode_seed).obs;
    hook_->on_reset(*env_);
    episode_start_ = Clock::now();
  }

  // ------------------------------------------------------------------ evaluation
  void evaluate_now() {
    if (!eval_env_) eval_env_ = options_.make_env(config_.env);
    int episodes =
        eval_env_->fixed_goal() ? config_.eval.episodes_fixed : config_.eval.episodes_random;
    auto policy = [this](std::span<const float> obs, std::span<float> action) {
      sac_.act(obs, /*deterministic=*/true, action);
    };
    EvalResult r = evaluate(*eval_env_, policy, episodes, eval_seed(config_.env.seed));
    eval_log_->row({double(state_.step), double(r.episodes), r.success_final, r.success_any,
                    r.mean_return, wall_s()});
    state_.last_eval = r;
    state_.last_eval_step = state_.step;
    state_.best_success = std::max(state_.best_success, r.success_final);
    if (r.success_final >= 1.0 && state_.first_solved_step < 0) {
      state_.first_solved_step = state_.step;
    }
    progress_.eval(state_.step, r);
  }

  // ------------------------------------------------------------------ checkpoints
  void checkpoint() {
    hook_->drain(buffer_);
    state_.metrics_bytes = metrics_->bytes();
    state_.eval_bytes = eval_log_->bytes();
    state_.wall_s = wall_s();
    learn::ArchiveWriter out(dir_.latest_checkpoint().string());
    save_trainer_state(out, state_, rng_, obs_, episode_actions_);
    sac_.save(out, "agent.");
    if (plain_) plain_->save(out, "plain.");
    buffer_.save(out);
    hook_->save(out);
    out.commit();
  }

  void resume() {
    learn::ArchiveReader in(dir_.latest_checkpoint().string());
    std::vector<float> saved_obs;
    restore_trainer_state(in, state_, rng_, saved_obs, episode_actions_, layout_, stats_.size());
    sac_.restore(in, "agent.");
    if (plain_) plain_->restore(in, "plain.");
    buffer_.restore(in);
    hook_->restore(in);
    replay_episode(saved_obs);
    metrics_ =
        std::make_unique<CsvLog>(dir_.metrics(), metrics_header(*hook_), state_.metrics_bytes);
    eval_log_ = std::make_unique<CsvLog>(dir_.eval(), kEvalHeader, state_.eval_bytes);
    wall_before_ = state_.wall_s;
  }

  // The environment's state is not saved: the episode in progress is replayed from its seed and
  // actions, which the environment contract makes bit-identical.
  void replay_episode(const std::vector<float>& saved_obs) {
    obs_ = env_->reset(state_.episode_seed).obs;
    for (size_t i = 0; i < episode_actions_.size(); i += layout_.action_dim) {
      obs_ = env_->step(std::span(episode_actions_).subspan(i, layout_.action_dim)).obs;
    }
    if (obs_ != saved_obs) {
      fail(
          "cannot resume from '{}': replaying the current episode did not reproduce the saved "
          "observation (is the environment deterministic, and the same task and seed?)",
          dir_.latest_checkpoint().string());
    }
  }

  bool plain_acts() const {
    const shaping::RelaySchedule* relay = plain_ ? hook_->relay() : nullptr;
    return relay != nullptr && relay->agent_at(state_.episode_step) == shaping::Agent::kPlain;
  }

  double wall_s() const {
    return wall_before_ + std::chrono::duration<double>(Clock::now() - session_start_).count();
  }

  TrainResult result_of(bool interrupted) const {
    return {dir_.root, state_.step,      resumed_from_,       state_.episode,          interrupted,
            wall_s(),  state_.last_eval, state_.best_success, state_.first_solved_step};
  }

  TrainOptions& options_;
  RunConfig config_;
  RunDir dir_;
  uint64_t seed_;
  std::unique_ptr<ShapingHook> hook_;
  std::unique_ptr<TrainEnv> env_, eval_env_;
  learn::ReplayLayout layout_;
  learn::ReplayBuffer buffer_;
  learn::Batch batch_;
  std::vector<float> reward_;                      // (batch) what SAC trains on
  std::vector<double> stats_;                      // (hook stats) of the last update
  std::vector<float> frame_before_, frame_after_;  // (frame_dim) filled by the hook
  std::vector<float> action_;                      // (action_dim)
  std::vector<float> obs_;                         // (obs_dim) current observation
  std::vector<float> episode_actions_;             // (episode_step x action_dim), for resume replay
  learn::Sac sac_;
  std::optional<learn::Sac> plain_;         // relay RL's plain agent (relay, furl*), else empty
  std::unique_ptr<SideThread> plain_side_;  // where plain_ updates (train.overlap_plain)
  Rng rng_;
  TrainerState state_;
  std::unique_ptr<CsvLog> metrics_, eval_log_;
  Progress progress_;
  Clock::time_point session_start_, episode_start_;
  double wall_before_ = 0;  // wall time of earlier sessions of this run
  int64_t resumed_from_ = 0;
};

}  // namespace

uint64_t eval_seed(int64_t run_seed) {
  return Rng::derive(static_cast<uint64_t>(run_seed), kEvalStream).next_u64();
}

TrainResult train(TrainOptions options) {
  validate(options.config);
  learn::set_torch_threads(options.config.train.threads);
  Trainer trainer(options);
  return trainer.run();
}

std::string summary_json(const TrainResult& r, const RunConfig& c) {
  nlohmann::json j = {
      {"run_dir", r.run_dir.string()},
      {"task", c.env.task},
      {"variant", c.env.variant},
      {"method", c.train.method},
      {"seed", c.env.seed},
      {"steps", r.steps},
      {"resumed_from", r.resumed_from},
      {"episodes", r.episodes},
      {"interrupted", r.interrupted},
      {"wall_s", r.wall_s},
      {"steps_per_s", r.wall_s > 0 ? r.steps / r.wall_s : 0.0},
      {"eval_success", r.last_eval.success_final},
      {"eval_success_any", r.last_eval.success_any},
      {"eval_return", r.last_eval.mean_return},
      {"best_eval_success", r.best_success},
      {"first_solved_step", r.first_solved_step},
  };
  return j.dump(2) + "\n";
}

}  // namespace lagea::experiments
