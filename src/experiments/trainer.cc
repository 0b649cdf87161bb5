#include "experiments/trainer.h"

#include <fmt/format.h>
#include <sched.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <nlohmann/json.hpp>
#include <optional>
#include <utility>

#include "core/error.h"
#include "core/files.h"
#include "core/rng_streams.h"
#include "experiments/agents.h"
#include "experiments/episode_card.h"
#include "experiments/episode_traces.h"
#include "experiments/feedback_channel.h"
#include "experiments/frame_encoder.h"
#include "experiments/method_runner.h"
#include "experiments/plot.h"
#include "experiments/progress.h"
#include "experiments/run_logs.h"
#include "experiments/stage_clock.h"
#include "experiments/stop_signals.h"
#include "experiments/trainer_state.h"
#include "experiments/where_ran.h"
#include "learn/mlp.h"
#include "learn/sac.h"

namespace lagea::experiments {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::optional<FrameEncoder> make_frames(const RunConfig& c, const TrainEnv& env) {
  if (!shaping::find_method(c.train.method).inputs.frames) return std::nullopt;
  return std::make_optional<FrameEncoder>(c.frames, c.image_encoder, env);
}

std::optional<FeedbackChannel> make_feedback(const RunConfig& c, const TrainEnv& env,
                                             const FrameEncoder* frames, MethodRunner& method,
                                             const RunDir& dir) {
  if (!method.spec().inputs.feedback) return std::nullopt;
  FeedbackChannelOptions o{
      c.delivery,    c.feedback,     c.shaping.key_frames.mode == "vlm",           frames->camera(),
      frames->dim(), dir.feedback(), stream_seed(c.env.seed, RngStream::kFeedback)};
  return std::make_optional<FeedbackChannel>(o, env, method.method(), *method.texts(),
                                             env.instruction());
}

// The replay layout: frames for methods with frames, a feedback embedding for feedback methods.
learn::ReplayLayout replay_layout(const TrainEnv& env, const FrameEncoder* frames,
                                  const MethodRunner& method) {
  return {env.obs_dim(), env.action_dim(), frames ? frames->dim() : 0,
          method.spec().inputs.feedback ? method.text_dim() : 0};
}

// The feedback channel's metrics.csv columns: none without feedback.
std::vector<std::string> count_columns(const MethodRunner& method) {
  return method.spec().inputs.feedback ? FeedbackChannel::columns() : std::vector<std::string>{};
}

// A diverged simulation ends its episode (truncated, counted), not the run.
void warn_divergence(const TrainerState& s) {
  fmt::print(stderr,
             "lagea: warning: the simulation diverged at step {} (episode {}): the episode "
             "ends, training goes on ({} so far)\n",
             s.step, s.episode, s.diverged_episodes);
}

// The environment's state is not saved: the episode in progress is replayed from its seed and
// actions, which the environment contract makes bit-identical. Throws lagea::Error otherwise.
std::vector<float> replay_episode(TrainEnv& env, const TrainerState& state,
                                  const std::vector<float>& actions,
                                  const std::vector<float>& saved_obs, const RunDir& dir) {
  std::vector<float> obs = env.reset(state.episode_seed).obs;
  const size_t n = static_cast<size_t>(env.action_dim());
  for (size_t i = 0; i < actions.size(); i += n)
    obs = env.step(std::span(actions).subspan(i, n)).obs;
  if (obs != saved_obs) {
    fail(
        "cannot resume from '{}': replaying the current episode did not reproduce the saved "
        "observation (is the environment deterministic, and the same task and seed?)",
        dir.latest_checkpoint().string());
  }
  return obs;
}

// The run's wall time up to its latest checkpoint, 0 where it is missing: a clock value only,
// the run goes on without it.
double checkpoint_wall_s(const RunDir& dir) {
  if (!fs::exists(dir.checkpoint_wall_s())) return 0;
  return std::strtod(read_file(dir.checkpoint_wall_s()).c_str(), nullptr);
}

// CPUs this process may run on: a Slurm task's or taskset's share, not the machine's cores.
int usable_cpus() {
  cpu_set_t set;
  return sched_getaffinity(0, sizeof set, &set) == 0 ? CPU_COUNT(&set) : 1;
}

class Trainer {
 public:
  Trainer(TrainOptions& o)
      : options_(o),
        config_(o.config),
        dir_{o.run_dir},
        env_(o.make_env(config_.env)),
        frames_(make_frames(config_, *env_)),
        method_(config_, *env_, frames()),
        buffer_(replay_layout(*env_, frames(), method_), config_.replay.capacity),
        batches_{learn::Batch(buffer_.layout(), config_.sac.batch_size),
                 learn::Batch(buffer_.layout(), config_.sac.batch_size)},
        reward_(config_.sac.batch_size),
        stats_(method_.columns().size()),
        feedback_(make_feedback(config_, *env_, frames(), method_, dir_)),
        agents_(config_, env_->obs_dim(), env_->action_dim(), method_.method().relay()),
        action_(env_->action_dim()),
        rng_(stream_rng(config_.env.seed, RngStream::kLoop)),
        progress_(o.out, config_.train.steps, config_.train.warmup),
        spare_cpu_(config_.train.threads == 1 && usable_cpus() >= 2) {
    state_.episode_stats.assign(stats_.size(), 0.0);
  }
  // An update that threw may leave the head training running on batches_, a later member.
  ~Trainer() {
    try {
      method_.wait();
    } catch (...) {  // the error already unwinding is the one to report
    }
  }

  TrainResult run() {
    fs::create_directories(dir_.checkpoints());
    RunDirLock lock(dir_);  // one process per run, for as long as it trains
    if (options_.resume) {
      resume();
    } else {
      // a restarted run rewrites every log; feedback.jsonl alone is appended to
      if (options_.restart) fs::remove(dir_.feedback()), fs::remove_all(dir_.cards());
      std::string toml = to_toml(config_);
      write_file_atomic(dir_.config(), toml);
      logs_.emplace(dir_, method_.columns(), count_columns(method_), toml);
      traces_.emplace(dir_.episodes());
      start_episode();
    }
    resumed_from_ = state_.step;
    record_where_ran(dir_, resumed_from_);
    StopSignals stop;  // a stop request checkpoints and returns at the next step
    // the episode's wall time is measured between the clock's laps, so the stages add up to it
    session_start_ = episode_start_ = clock_.start();
    int64_t multiply_adds = learn::gemm_multiply_adds();
    while (state_.step < config_.train.steps && !stop.requested()) step();
    multiply_adds = learn::gemm_multiply_adds() - multiply_adds;
    bool interrupted = stop.requested();
    // checkpoint first: the closing evaluation is a report, so a resumed run must not see it
    checkpoint(interrupted);
    if (!interrupted && state_.last_eval_step != state_.step) evaluate_now();
    progress_.finish();
    TrainResult result = state_.result(dir_.root, resumed_from_, interrupted, wall_s());
    result.ms_per_step = clock_.session();
    if (feedback_) result.feedback = feedback_->named_totals();
    int64_t updating = state_.step - std::max(resumed_from_, config_.train.warmup);
    result.gemm_multiply_adds_per_step = updating > 0 ? double(multiply_adds) / updating : 0.0;
    write_file_atomic(dir_.summary(), summary_json(result, config_));
    plot_finished_run(dir_);
    return result;
  }

 private:
  // ------------------------------------------------------------------ one env step
  // Each stage ends with a lap of clock_ (the per-stage time breakdown).
  void step() {
    act();                                                  // warm-up, relay's plain agent, SAC
    EnvStep s = physics();                                  // env step
    if (frames_) frames_->step(*env_, s.success, &clock_);  // render + encode
    record(s);                                              // the feedback channel's record
    store(s);                                               // replay row
    if (state_.step > config_.train.warmup) update();       // shaping reward, heads, SAC
    if (s.terminated || s.truncated) {
      end_episode();
    } else {
      obs_ = std::move(s.obs);
    }
    if (state_.step % config_.eval.every == 0) evaluate_now();
    // and one right after warm-up, so a run killed early still resumes
    if (state_.step % config_.train.checkpoint_every == 0 || state_.step == config_.train.warmup) {
      checkpoint();
    }
    progress_.update(state_.step);
  }

  void act() {
    if (state_.step < config_.train.warmup) {
      for (auto& a : action_) a = static_cast<float>(rng_.uniform(-1, 1));
    } else {
      agents_.act(obs_, state_.episode_step, rng_, action_);
    }
    clock_.lap(Stage::kAct);
  }

  EnvStep physics() {
    EnvStep s = env_->step(action_);
    clock_.lap(Stage::kPhysics);
    return s;
  }

  void record(const EnvStep& s) {
    if (!feedback_) return;
    feedback_->record(*env_, s.info);
    clock_.lap(Stage::kRecord);
  }

  void store(const EnvStep& s) {
    int64_t row =
        buffer_.add({.obs = obs_,
                     .action = action_,
                     .reward = s.reward,
                     .next_obs = s.obs,
                     .terminated = s.terminated,
                     .success = s.success,
                     .episode = state_.episode,
                     .step = state_.episode_step,
                     .frame_before = frames_ ? frames_->before() : std::span<const float>{},
                     .frame_after = frames_ ? frames_->after() : std::span<const float>{}});
    episode_actions_.insert(episode_actions_.end(), action_.begin(), action_.end());
    state_.add_step(row, s.reward, s.success, s.diverged);
    clock_.lap(Stage::kStore);
  }

  void update() {
    for (int u = 0; u < config_.train.updates_per_step; ++u) {
      // into the batch the last update's head training does not read
      learn::Batch& batch = batches_[next_batch_];
      next_batch_ ^= 1;
      buffer_.sample(rng_, batch);
      clock_.lap(Stage::kSample);
      settle();
      agents_.begin_update(batch);  // relay's plain agent starts: it needs no shaped reward
      clock_.lap(Stage::kSample);
      method_.begin(batch, state_.step, reward_, stats_);  // reward; heads start training
      clock_.lap(Stage::kReward);
      // SAC; waits for the plain agent. Its critics may share out while no heads train.
      unsettled_ = agents_.update(batch, reward_, spare_cpu_ && !method_.training_heads());
      clock_.lap(Stage::kSac);
    }
  }

  // Waits for the last update's head training and counts that update. The heads train on
  // through the next step's act, physics, render, store and replay sample, none of which reads
  // them; the next update's reward, an episode's end, an evaluation and a checkpoint settle
  // first.
  void settle() {
    if (!unsettled_) return;
    method_.finish(stats_);
    clock_.lap(Stage::kWaitHeads);
    state_.add_update(*unsettled_, stats_);
    unsettled_.reset();
  }

  // ------------------------------------------------------------------ episodes
  void end_episode() {
    settle();
    if (state_.diverged) warn_divergence(state_);
    EpisodeRows rows{state_.episode, state_.episode_first_row, state_.episode_step};
    shaping::KeyFrames keys;
    if (feedback_) {
      keys = feedback_->end_episode(rows, frames_->episode(), buffer_);  // key frames + reflection
      const FeedbackChannel::Counts& c = feedback_->totals();
      progress_.feedback(c.delivered, c.repaired, c.failed, c.late);
    } else if (frames_) {
      keys = method_.method().on_episode_end(frames_->episode());  // success EMA, stores, relay
    }
    clock_.side_total(SideJob::kHeads, method_.side_busy_s());
    clock_.side_total(SideJob::kPlainSac, agents_.plain_busy_s());
    traces_->write({state_.episode, state_.step, state_.episode_seed, env_->action_dim(),
                    episode_actions_, std::move(keys)});
    draw_card();
    // from the previous episode's end to this one's: its stages add up to it
    Clock::time_point end = clock_.lap(Stage::kEpisodeEnd);
    double seconds =
        std::chrono::duration<double>(end - std::exchange(episode_start_, end)).count();
    // the counts as they stand now, this episode's request and the deliveries it was due included
    std::vector<double> counts(count_columns(method_).size());
    if (feedback_) feedback_->counts(counts);
    logs_->episode(state_, seconds, counts, clock_.end_episode());
    progress_.episode(state_.success_final);
    ++state_.episode;
    start_episode();
  }

  // The card of the episode whose reflection entered its rows just now (with feedback, the one
  // delivery.lag before; else the one that ended), every cards.every episodes. A card is a
  // picture: one that cannot be drawn is a note, not a failed run.
  void draw_card() {
    int64_t episode = state_.episode - (feedback_ ? config_.delivery.lag : 0);
    if (config_.cards.every == 0 || episode < 0 || episode % config_.cards.every != 0) return;
    try {
      write_episode_card(dir_.root, episode, {}, options_.make_env);
    } catch (const Error& e) {
      fmt::print(stderr, "lagea: note: the card of episode {} was not drawn ({})\n", episode,
                 e.what());
    }
  }

  void start_episode() {
    state_.begin_episode(rng_.next_u64());
    episode_actions_.clear();
    obs_ = env_->reset(state_.episode_seed).obs;
    if (frames_) frames_->reset(*env_);
    if (feedback_) feedback_->reset();
    agents_.begin_episode();
    clock_.lap(Stage::kEpisodeEnd);
  }

  // ------------------------------------------------------------------ evaluation
  void evaluate_now() {
    settle();
    if (!eval_env_) eval_env_ = options_.make_env(config_.env);
    int episodes =
        eval_env_->fixed_goal() ? config_.eval.episodes_fixed : config_.eval.episodes_random;
    auto policy = [this](std::span<const float> obs, std::span<float> action) {
      agents_.act_deterministic(obs, action);
    };
    EvalResult r = evaluate(*eval_env_, policy, episodes, eval_seed(config_.env.seed));
    logs_->eval(state_.step, r, wall_s());
    state_.add_eval(r);
    progress_.eval(state_.step, r);
    clock_.lap(Stage::kEval);
  }

  // ------------------------------------------------------------------ checkpoints
  // `stopping`: a stop signal ends the run, so reflections in flight get delivery.stop_drain_s.
  void checkpoint(bool stopping = false) {
    settle();
    const auto& d = config_.delivery;
    if (feedback_) feedback_->drain(stopping ? d.stop_drain_s : d.drain_timeout_s, stopping);
    logs_->sizes(state_);
    double wall = wall_s();
    learn::ArchiveWriter out(dir_.latest_checkpoint().string());
    save_trainer_state(out, state_, rng_, obs_, episode_actions_);
    agents_.save(out);
    buffer_.save(out);
    if (frames_) frames_->save(out);
    if (feedback_) feedback_->save(out);
    method_.save(out);
    out.commit();
    // a kill between the two loses only this checkpoint's share of summary.json's wall_s
    write_file_atomic(dir_.checkpoint_wall_s(), fmt::format("{}\n", wall));
    clock_.lap(Stage::kCheckpoint);
  }

  void resume() {
    learn::ArchiveReader in(dir_.latest_checkpoint().string());
    std::vector<float> saved_obs;
    restore_trainer_state(in, state_, rng_, saved_obs, episode_actions_, buffer_.layout(),
                          stats_.size());
    if (config_.train.steps < state_.step) {
      fail("cannot resume '{}' to {} steps: it has done {} already (give a larger --steps)",
           dir_.root.string(), config_.train.steps, state_.step);
    }
    agents_.restore(in);
    buffer_.restore(in);
    if (frames_) frames_->restore(in);
    if (feedback_) feedback_->restore(in);
    method_.restore(in);
    obs_ = replay_episode(*env_, state_, episode_actions_, saved_obs, dir_);
    logs_.emplace(dir_, method_.columns(), count_columns(method_), to_toml(config_), &state_);
    traces_.emplace(dir_.episodes(), state_.episode);
    wall_before_ = checkpoint_wall_s(dir_);
  }

  const FrameEncoder* frames() const { return frames_ ? &*frames_ : nullptr; }

  double wall_s() const {
    return wall_before_ + std::chrono::duration<double>(Clock::now() - session_start_).count();
  }

  TrainOptions& options_;
  RunConfig config_;
  RunDir dir_;
  std::unique_ptr<TrainEnv> env_, eval_env_;
  std::optional<FrameEncoder> frames_;  // methods with frames
  MethodRunner method_;
  learn::ReplayBuffer buffer_;
  // Two, alternating: the head training reads its update's batch until settle()
  std::array<learn::Batch, 2> batches_;
  int next_batch_ = 0;
  std::vector<float> reward_;                 // (batch) what SAC trains on
  std::vector<double> stats_;                 // (method columns) of the last update
  std::optional<learn::SacStats> unsettled_;  // the last update's SAC, its heads still training
  std::optional<FeedbackChannel> feedback_;   // methods with feedback
  Agents agents_;
  std::vector<float> action_;           // (action_dim)
  std::vector<float> obs_;              // (obs_dim) current observation
  std::vector<float> episode_actions_;  // (episode_step x action_dim), for resume replay
  Rng rng_;
  TrainerState state_;
  std::optional<RunLogs> logs_;
  std::optional<EpisodeTraces> traces_;
  Progress progress_;
  StageClock clock_;
  Clock::time_point session_start_, episode_start_;
  double wall_before_ = 0;  // wall time of earlier sessions of this run
  int64_t resumed_from_ = 0;
  bool spare_cpu_;  // libtorch keeps to one thread and the process may use a second CPU
};

}  // namespace

uint64_t eval_seed(int64_t run_seed) { return stream_seed(run_seed, RngStream::kEval); }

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
      {"diverged_episodes", r.diverged_episodes},
  };
  // what became of the episodes' reflections, counted where the loop stood at the end
  for (const auto& [name, count] : r.feedback) j["feedback"][name] = count;
  // this session's breakdown (NaN, e.g. nothing timed, is written as null) and arithmetic
  for (const auto& [stage, ms] : r.ms_per_step) j["ms_per_step"][stage] = ms;
  j["gemm_multiply_adds_per_step"] = r.gemm_multiply_adds_per_step;
  return j.dump(2) + "\n";
}

}  // namespace lagea::experiments
