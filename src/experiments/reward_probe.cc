#include "experiments/reward_probe.h"

#include <fmt/format.h>
#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <optional>

#include "core/error.h"
#include "core/nearest.h"
#include "core/rng_streams.h"
#include "encoders/embeddings.h"
#include "experiments/episode_traces.h"
#include "experiments/probe_pipeline.h"
#include "experiments/run_dir.h"
#include "experiments/trainer_state.h"
#include "learn/archive.h"

namespace lagea::experiments {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Sub-streams of the run seed's probe stream.
enum class ProbeDraws : uint64_t { kEpisodes = 0, kNoise = 1, kBatches = 2 };

Rng probe_rng(int64_t seed, ProbeDraws draws) {
  return Rng::derive(stream_seed(seed, RngStream::kProbe), static_cast<uint64_t>(draws));
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

template <class T>
void append(std::vector<T>& to, std::span<const T> values) {
  to.insert(to.end(), values.begin(), values.end());
}

// Sets the action of step t; false when the episode has no step t.
using ActionSource = std::function<bool(int t, std::vector<float>& action)>;

// An episode from `seed` with the actions of `act`, until they or the episode end.
ProbeEpisode record_episode(TrainEnv& env, FrameEncoder& frames, uint64_t seed, double quality,
                            const ActionSource& act) {
  ProbeEpisode e{.seed = seed, .quality = quality};
  EnvStep s = env.reset(seed);
  frames.reset(env);
  append<float>(e.obs, s.obs);
  append<float>(e.frames, frames.after());
  std::vector<float> action(env.action_dim());
  for (int t = 0; !s.terminated && !s.truncated && act(t, action); ++t) {
    s = env.step(action);
    frames.step(env, s.success);
    append<float>(e.actions, action);
    append<float>(e.obs, s.obs);
    append<float>(e.frames, frames.after());
    e.success.push_back(s.success);
    e.terminated.push_back(s.terminated);
    e.progress.push_back(s.reward);
    e.infos.push_back(s.info);
  }
  return e;
}

// The expert, each action replaced by a uniform random one with probability `epsilon`.
ProbeEpisode record_expert_episode(TrainEnv& env, FrameEncoder& frames, uint64_t seed,
                                   double epsilon, Rng& rng) {
  return record_episode(env, frames, seed, 1.0 - epsilon, [&](int, std::vector<float>& action) {
    if (rng.uniform(0, 1) < epsilon) {
      for (auto& a : action) a = static_cast<float>(rng.uniform(-1, 1));
    } else {
      action = env.expert_action();
    }
    return true;
  });
}

// A training episode of a run again, from its reset seed and actions.
ProbeEpisode replay_trace(TrainEnv& env, FrameEncoder& frames, const EpisodeTrace& trace,
                          double quality) {
  return record_episode(env, frames, trace.seed, quality, [&](int t, std::vector<float>& action) {
    if (t >= trace.length()) return false;
    action.assign(trace.action(t).begin(), trace.action(t).end());
    return true;
  });
}

std::vector<ScoredEpisode> scored(const std::vector<const ProbeEpisode*>& episodes) {
  std::vector<ScoredEpisode> out;
  for (const auto* e : episodes) {
    double progress = 0;
    for (double p : e->progress) progress += p / e->steps();
    out.push_back({e->quality, progress, e->success, e->progress, {}});
  }
  return out;
}

// -||e - g||: how near the frame after each step is to the goal image `goal` in the image
// encoder's space (what FuRL's ranking orders frames by before the first success).
std::vector<double> goal_nearness(const ProbeEpisode& e, std::span<const float> goal) {
  std::vector<double> out;
  for (int t = 0; t < e.steps(); ++t) {
    std::span<const float> x = e.frame_after(t, goal.size());
    double sq = 0;
    for (size_t k = 0; k < goal.size(); ++k) sq += std::pow(x[k] - goal[k], 2);
    out.push_back(-std::sqrt(sq));
  }
  return out;
}

// Task progress, its change per step and uniform noise: the probe's calibration (a potential
// should score like the first, a delta reward like the second, nothing should score below noise);
// and the frames' nearness to the goal image, what every goal-image method builds on.
VariantScores reference_scores(const std::vector<const ProbeEpisode*>& heldout,
                               std::span<const float> goal, double discount, Rng& rng) {
  std::vector<ScoredEpisode> progress = scored(heldout), change = progress, noise = progress,
                             nearness = progress;
  for (size_t i = 0; i < heldout.size(); ++i) {
    const std::vector<double>& p = heldout[i]->progress;
    progress[i].signal = p;
    nearness[i].signal = goal_nearness(*heldout[i], goal);
    for (size_t t = 0; t < p.size(); ++t) {
      change[i].signal.push_back(t == 0 ? 0.0 : p[t] - p[t - 1]);
      noise[i].signal.push_back(rng.uniform(0, 1));
    }
  }
  return {.variant = "reference",
          .what =
              "task progress (the dense reward), its change per step, uniform noise, the "
              "frame embedding's nearness to the goal image's (-L2)",
          .signals = {score_signal("task_progress", progress, discount),
                      score_signal("task_progress_change", change, discount),
                      score_signal("random", noise, discount),
                      score_signal("goal_image_nearness", nearness, discount)}};
}

RunConfig variant_config(const RunConfig& base, const ProbeVariant& v) {
  RunConfig c = base;
  c.train.method = v.method;
  configure(c, "", v.sets);
  if (!shaping::find_method(v.method).inputs.frames) {
    fail("probe variant '{}': method '{}' has no learned reward to probe", v.name, v.method);
  }
  return c;
}

// The method's reward terms on the `rows` of the `heldout` episodes, scored, into `out`.
void score_rows(ProbePipeline& pipeline, const std::vector<const ProbeEpisode*>& heldout,
                const std::vector<int64_t>& rows, double discount, VariantScores& out) {
  MethodRunner::RewardTerms terms = pipeline.score(rows);
  out.stats = std::move(terms.stats);
  for (const auto& [name, values] : terms.terms) {
    std::vector<ScoredEpisode> episodes = scored(heldout);
    auto next = values.begin();
    for (size_t i = 0; i < heldout.size(); ++i) {
      episodes[i].signal.assign(next, next + heldout[i]->steps());
      next += heldout[i]->steps();
    }
    out.signals.push_back(score_signal(name, episodes, discount));
  }
}

// Trains the variant's heads on the training episodes, then scores the held-out ones' rows as
// one batch, so its statistics (and lagea's batch-level progress P) pool every held-out row.
VariantScores probe_variant(const RunConfig& base, const ProbeVariant& v, const ProbeData& data,
                            const RewardProbeConfig& probe, TrainEnv& env,
                            const FrameEncoder& frames, const fs::path& log) {
  RunConfig c = variant_config(base, v);
  ProbePipeline pipeline(c, data, env, frames, log);
  for (const auto& e : data.episodes) {
    if (!e.heldout) pipeline.add(e);
  }
  auto start = Clock::now();
  Rng rng = probe_rng(c.env.seed, ProbeDraws::kBatches);
  pipeline.train(probe.updates, rng);
  VariantScores out{.variant = v.name, .what = v.what, .train_s = seconds_since(start)};
  // held-out episodes enter after the training: their rows are scored, never sampled
  std::vector<const ProbeEpisode*> heldout;
  std::vector<int64_t> rows;
  for (const auto& e : data.episodes) {
    if (!e.heldout) continue;
    heldout.push_back(&e);
    for (int64_t r : pipeline.add(e)) rows.push_back(r);
  }
  score_rows(pipeline, heldout, rows, c.sac.gamma, out);
  return out;
}

// The result's episodes, seeds and successes, and its reference row (task progress, noise,
// nearness to the goal image `goal`).
RewardProbeResult new_result(const RunConfig& config, const ProbeData& data,
                             std::span<const float> goal) {
  RewardProbeResult result{config.env.task, config.env.variant};
  result.record_s = data.record_s;
  std::vector<const ProbeEpisode*> heldout;
  for (const auto& e : data.episodes) {
    (e.heldout ? result.heldout_seeds : result.train_seeds).push_back(e.seed);
    if (!e.heldout) continue;
    heldout.push_back(&e);
    result.heldout_successes += std::find(e.success.begin(), e.success.end(), 1) != e.success.end();
  }
  Rng noise = probe_rng(config.env.seed, ProbeDraws::kNoise);
  result.rows.push_back(reference_scores(heldout, goal, config.sac.gamma, noise));
  return result;
}

// What metrics.csv logged of each finished episode: (length, return, success at any step).
struct LoggedEpisode {
  double length = 0, ret = 0;
  bool success = false;
};

std::map<int64_t, LoggedEpisode> logged_episodes(const fs::path& metrics_csv) {
  const CsvTable t = read_csv(metrics_csv);
  const int episode = t.column("episode"), length = t.column("length"), ret = t.column("return"),
            any = t.column("success_any");
  std::map<int64_t, LoggedEpisode> out;
  for (const auto& row : t.rows) {
    out[static_cast<int64_t>(row[episode])] = {row[length], row[ret], row[any] != 0};
  }
  return out;
}

// `count` of the traces in `path` that metrics.csv has logged (a run still training may have
// written a trace before its row), evenly spaced from the first to the last.
std::vector<EpisodeTrace> spaced_traces(const fs::path& path,
                                        const std::map<int64_t, LoggedEpisode>& logged, int count) {
  std::vector<EpisodeTrace> all;
  for (auto& t : read_episode_traces(path)) {
    if (logged.count(t.episode)) all.push_back(std::move(t));
  }
  if (all.size() < 2) {
    fail("'{}' holds {} logged episode(s); the run probe needs two", path.string(), all.size());
  }
  std::vector<EpisodeTrace> out;
  const int n = std::min<int>(count, static_cast<int>(all.size()));
  for (int i = 0; i < n; ++i) out.push_back(std::move(all[i * (all.size() - 1) / (n - 1)]));
  return out;
}

// The trace's actions on `env` (the run's environment, its reward as trained) must give the
// episode metrics.csv logged: its length, return and success. Otherwise the scene, task or build
// differ from the run's, and the probe would score other states. (Under a sparse reward an
// episode without a success returns minus its length whatever it did: the frame check below is
// the sharper one.)
void check_outcome(TrainEnv& env, const EpisodeTrace& trace, const LoggedEpisode& logged,
                   const fs::path& run_dir) {
  EnvStep s = env.reset(trace.seed);
  double ret = 0;
  bool success = false;
  for (int t = 0; t < trace.length(); ++t) {
    s = env.step(trace.action(t));
    ret += s.reward;
    success = success || s.success;
  }
  if (trace.length() == logged.length && success == logged.success &&
      std::abs(ret - logged.ret) <= 1e-6 * std::max(1.0, std::abs(ret))) {
    return;
  }
  fail(
      "replaying episode {} of '{}' gives {} steps, return {}, {}; training logged {}, {}, {}: "
      "the scene, task or build differ from the run's (where.jsonl names its commit)",
      trace.episode, run_dir.string(), trace.length(), ret, success ? "a success" : "no success",
      logged.length, logged.ret, logged.success ? "a success" : "no success");
}

// Where the trace holds the goal-similarity curve of the episode's frames (lagea, raw
// key-frame space: cos of each frame after an action with the goal image), the replayed frames
// must give it again: the frames the probe scores are the ones the run trained on.
void check_frames(const RunConfig& c, const EpisodeTrace& trace, const ProbeEpisode& e,
                  std::span<const float> goal, const fs::path& run_dir) {
  const std::vector<float>& logged = trace.key_frames.similarity;
  if (logged.empty() || c.shaping.key_frames.space != "raw") return;
  for (int t = 0; t < e.steps() && t < static_cast<int>(logged.size()); ++t) {
    const double cos = encoders::cosine(e.frame_after(t, goal.size()), goal);
    if (std::abs(cos - logged[t]) > 1e-4) {
      fail(
          "replaying episode {} of '{}': the frame after step {} is at similarity {:.6f} to the "
          "goal image, where training logged {:.6f}: the scene, camera or image encoder differ "
          "from the run's",
          trace.episode, run_dir.string(), t, cos, logged[t]);
    }
  }
}

}  // namespace

const std::vector<ProbeVariant>& probe_variants() {
  static const std::vector<ProbeVariant> table = {
      {"liv", "liv", {}, "LIV: cosine of frame and instruction embeddings"},
      {"liv-proj", "liv-proj", {}, "LIV through frozen random projection heads"},
      {"furl", "furl", {}, "FuRL: projection heads trained by its goal ranking"},
      {"furl-no-goal", "furl-no-goal", {}, "FuRL without the goal image"},
      {"lagea", "lagea", {}, "LaGEA as configured"},
      {"lagea/no-key-frames",
       "lagea",
       {"shaping.key_frames.mode=uniform"},
       "key-frame ablation: every weight 1"},
      {"lagea/random-key-frames",
       "lagea",
       {"shaping.key_frames.mode=random"},
       "key frames at random steps"},
      {"lagea/even-key-frames",
       "lagea",
       {"shaping.key_frames.mode=even"},
       "key frames evenly spaced (the paper's 'uniform' key frames)"},
      {"lagea/free-form",
       "lagea",
       {"feedback.mode=freeform"},
       "feedback quality ablation: free text, no schema"},
      {"lagea/no-alignment",
       "lagea",
       {"shaping.heads.train=false"},
       "no feedback alignment: frozen random heads"},
      {"lagea/fixed-rho", "lagea", {"shaping.rho.adaptive=false"}, "keep all, drop adaptive rho"},
      {"lagea/no-delta",
       "lagea",
       {"shaping.reward.absolute=true"},
       "absolute similarities instead of temporal deltas"},
      {"lagea/linear-delta",
       "lagea",
       {"shaping.reward.linear_delta=true"},
       "deltas without their tanh: exactly potential-based (not a paper ablation)"},
  };
  return table;
}

const ProbeVariant& find_probe_variant(const std::string& name) {
  for (const auto& v : probe_variants()) {
    if (v.name == name) return v;
  }
  std::vector<std::string> names;
  for (const auto& v : probe_variants()) names.push_back(v.name);
  fail("unknown probe variant '{}'{}; choose from {}", name, did_you_mean(name, names),
       fmt::join(names, ", "));
}

ProbeData record_probe_episodes(TrainEnv& env, FrameEncoder& frames,
                                const RewardProbeConfig& config, int64_t seed, std::FILE* log) {
  if (config.epsilons.empty()) fail("the reward probe needs at least one epsilon level");
  for (double e : config.epsilons) {
    if (!(e >= 0 && e <= 1)) fail("epsilon {} is not a probability in [0, 1]", e);
  }
  if (config.train_episodes < 1 || config.heldout_episodes < 1) {
    fail("the reward probe needs at least one training and one held-out episode per level");
  }
  auto start = Clock::now();
  ProbeData data{{}, env.obs_dim(), env.action_dim(), frames.dim()};
  Rng rng = probe_rng(seed, ProbeDraws::kEpisodes);
  for (bool heldout : {false, true}) {
    int n = heldout ? config.heldout_episodes : config.train_episodes;
    for (double epsilon : config.epsilons) {
      for (int i = 0; i < n; ++i) {
        data.episodes.push_back(record_expert_episode(env, frames, rng.next_u64(), epsilon, rng));
        data.episodes.back().heldout = heldout;
      }
      if (log) {
        fmt::print(log, "  recorded {} {} episode(s) at epsilon {} ({:.0f} s)\n", n,
                   heldout ? "held-out" : "training", epsilon, seconds_since(start));
        std::fflush(log);
      }
    }
  }
  data.record_s = seconds_since(start);
  return data;
}

RewardProbeResult probe_rewards(const RunConfig& config, const RewardProbeConfig& probe,
                                const std::vector<std::string>& variants,
                                const fs::path& feedback_dir, std::FILE* log) {
  for (const auto& name : variants) variant_config(config, find_probe_variant(name));
  env::EnvConfig dense = config.env;
  dense.reward = "dense";  // the probe's measure of task progress
  auto env = make_task_env(dense);
  FrameEncoder frames(config.frames, config.image_encoder, *env);
  ProbeData data = record_probe_episodes(*env, frames, probe, config.env.seed, log);
  RewardProbeResult result = new_result(config, data, frames.goal(*env));
  result.recorded = fmt::format(
      "{} training and {} held-out episodes ({} held-out with a success) at epsilon {}; {} head "
      "updates; recorded in {:.0f} s.",
      result.train_seeds.size(), result.heldout_seeds.size(), result.heldout_successes,
      fmt::join(probe.epsilons, ", "), probe.updates, result.record_s);
  fs::create_directories(feedback_dir);
  for (const auto& name : variants) {
    const ProbeVariant& v = find_probe_variant(name);
    std::string file = v.name;
    std::replace(file.begin(), file.end(), '/', '_');  // lagea/free-form: lagea_free-form.jsonl
    fs::path log_path = feedback_dir / (file + ".jsonl");
    result.rows.push_back(probe_variant(config, v, data, probe, *env, frames, log_path));
    if (log) {
      fmt::print(log, "  {}: {} head updates in {:.1f} s, {} held-out episodes scored\n", v.name,
                 probe.updates, result.rows.back().train_s, result.heldout_seeds.size());
      std::fflush(log);
    }
  }
  return result;
}

RewardProbeResult probe_run(const fs::path& run_dir, int count, const fs::path& feedback_log,
                            std::FILE* log) {
  if (count < 2) fail("the run probe needs at least two episodes, not {}", count);
  RunDir run{run_dir};
  if (!fs::exists(run.config()))
    fail("'{}' is not a run directory (no config.toml)", run_dir.string());
  if (!fs::exists(run.latest_checkpoint())) {
    fail("run '{}' has no checkpoint to take its heads from", run_dir.string());
  }
  RunConfig c;
  configure(c, run.config().string(), {});
  if (!shaping::find_method(c.train.method).inputs.frames) {
    fail("run '{}' trains '{}', which has no learned reward to probe", run_dir.string(),
         c.train.method);
  }
  // opened first: a checkpoint that cannot be read is refused before anything is written
  learn::ArchiveReader checkpoint(run.latest_checkpoint().string());
  auto start = Clock::now();
  const std::map<int64_t, LoggedEpisode> logged = logged_episodes(run.metrics());
  std::vector<EpisodeTrace> traces = spaced_traces(run.episodes(), logged, count);
  auto as_trained = make_task_env(c.env);
  env::EnvConfig dense = c.env;
  dense.reward = "dense";  // the probe's measure of task progress
  auto env = make_task_env(dense);
  FrameEncoder frames(c.frames, c.image_encoder, *env);
  const std::vector<float> goal = frames.goal(*env);
  ProbeData data{{}, env->obs_dim(), env->action_dim(), frames.dim()};
  const double last = static_cast<double>(std::max<int64_t>(traces.back().episode, 1));
  for (const auto& t : traces) {
    check_outcome(*as_trained, t, logged.at(t.episode), run_dir);
    data.episodes.push_back(replay_trace(*env, frames, t, t.episode / last));
    data.episodes.back().heldout = true;
    check_frames(c, t, data.episodes.back(), goal, run_dir);
  }
  data.record_s = seconds_since(start);
  if (log) {
    fmt::print(log, "  replayed {} of the run's episodes ({:.0f} s)\n", traces.size(),
               data.record_s);
    std::fflush(log);
  }
  RewardProbeResult result = new_result(c, data, goal);
  VariantScores scores{.variant = method_label(c.train), .what = "the run's method and heads"};
  fs::create_directories(feedback_log.parent_path());  // only once the run has been checked
  ProbePipeline pipeline(c, data, *env, frames, feedback_log);
  // the checkpoint's heads before the episodes enter (key frames in projected space come from
  // them), and again after, dropping what their bookkeeping changed (stores, success rates)
  pipeline.restore(checkpoint);
  std::vector<const ProbeEpisode*> heldout;
  std::vector<int64_t> rows;
  for (const auto& e : data.episodes) {
    heldout.push_back(&e);
    for (int64_t r : pipeline.add(e)) rows.push_back(r);
  }
  pipeline.restore(checkpoint);
  score_rows(pipeline, heldout, rows, c.sac.gamma, scores);
  result.rows.push_back(std::move(scores));
  result.recorded = fmt::format(
      "{} of the run's training episodes, evenly spaced from episode {} (step {}) to {} (step {}), "
      "replayed from episodes.jsonl ({} with a success); scored by the heads of its checkpoint at "
      "step {}, no head update; quality is the episode's place in training (0 first, 1 last).",
      traces.size(), traces.front().episode, traces.front().step, traces.back().episode,
      traces.back().step, result.heldout_successes, checkpoint_step(checkpoint));
  return result;
}

}  // namespace lagea::experiments
