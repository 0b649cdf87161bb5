#include "experiments/reward_probe.h"

#include <fmt/format.h>
#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "core/error.h"
#include "core/nearest.h"
#include "core/rng_streams.h"
#include "experiments/probe_pipeline.h"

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

// The expert, each action replaced by a uniform random one with probability `epsilon`.
ProbeEpisode record_episode(TrainEnv& env, FrameEncoder& frames, uint64_t seed, double epsilon,
                            Rng& rng) {
  ProbeEpisode e{.seed = seed, .epsilon = epsilon};
  EnvStep s = env.reset(seed);
  frames.reset(env);
  append<float>(e.obs, s.obs);
  append<float>(e.frames, frames.after());
  std::vector<float> action(env.action_dim());
  do {
    if (rng.uniform(0, 1) < epsilon) {
      for (auto& a : action) a = static_cast<float>(rng.uniform(-1, 1));
    } else {
      action = env.expert_action();
    }
    s = env.step(action);
    frames.step(env, s.success);
    append<float>(e.actions, action);
    append<float>(e.obs, s.obs);
    append<float>(e.frames, frames.after());
    e.success.push_back(s.success);
    e.terminated.push_back(s.terminated);
    e.progress.push_back(s.reward);
    e.infos.push_back(s.info);
  } while (!s.terminated && !s.truncated);
  return e;
}

std::vector<ScoredEpisode> scored(const std::vector<const ProbeEpisode*>& episodes) {
  std::vector<ScoredEpisode> out;
  for (const auto* e : episodes) {
    double progress = 0;
    for (double p : e->progress) progress += p / e->steps();
    out.push_back({1.0 - e->epsilon, progress, e->success, e->progress, {}});
  }
  return out;
}

// Task progress, its change per step and uniform noise: the probe's calibration (a potential
// should score like the first, a delta reward like the second, nothing should score below noise).
VariantScores reference_scores(const std::vector<const ProbeEpisode*>& heldout, double discount,
                               Rng& rng) {
  std::vector<ScoredEpisode> progress = scored(heldout), change = progress, noise = progress;
  for (size_t i = 0; i < heldout.size(); ++i) {
    const std::vector<double>& p = heldout[i]->progress;
    progress[i].signal = p;
    for (size_t t = 0; t < p.size(); ++t) {
      change[i].signal.push_back(t == 0 ? 0.0 : p[t] - p[t - 1]);
      noise[i].signal.push_back(rng.uniform(0, 1));
    }
  }
  return {.variant = "reference",
          .what = "task progress (the dense reward), its change per step, uniform noise",
          .signals = {score_signal("task_progress", progress, discount),
                      score_signal("task_progress_change", change, discount),
                      score_signal("random", noise, discount)}};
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
  MethodRunner::RewardTerms terms = pipeline.score(rows);
  out.stats = std::move(terms.stats);
  for (const auto& [name, values] : terms.terms) {
    std::vector<ScoredEpisode> episodes = scored(heldout);
    auto next = values.begin();
    for (size_t i = 0; i < heldout.size(); ++i) {
      episodes[i].signal.assign(next, next + heldout[i]->steps());
      next += heldout[i]->steps();
    }
    out.signals.push_back(score_signal(name, episodes, c.sac.gamma));
  }
  return out;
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
        data.episodes.push_back(record_episode(env, frames, rng.next_u64(), epsilon, rng));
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
  RewardProbeResult result{config.env.task, config.env.variant};
  result.record_s = data.record_s;
  std::vector<const ProbeEpisode*> heldout;
  for (const auto& e : data.episodes) {
    (e.heldout ? result.heldout_seeds : result.train_seeds).push_back(e.seed);
    if (!e.heldout) continue;
    heldout.push_back(&e);
    for (uint8_t s : e.success) {
      if (s) {
        ++result.heldout_successes;
        break;
      }
    }
  }
  Rng noise = probe_rng(config.env.seed, ProbeDraws::kNoise);
  result.rows.push_back(reference_scores(heldout, config.sac.gamma, noise));
  fs::create_directories(feedback_dir);
  for (const auto& name : variants) {
    const ProbeVariant& v = find_probe_variant(name);
    std::string file = v.name;
    std::replace(file.begin(), file.end(), '/', '_');  // lagea/free-form: lagea_free-form.jsonl
    fs::path log_path = feedback_dir / (file + ".jsonl");
    result.rows.push_back(probe_variant(config, v, data, probe, *env, frames, log_path));
    if (log) {
      fmt::print(log, "  {}: {} head updates in {:.1f} s, {} held-out episodes scored\n", v.name,
                 probe.updates, result.rows.back().train_s, heldout.size());
      std::fflush(log);
    }
  }
  return result;
}

}  // namespace lagea::experiments
