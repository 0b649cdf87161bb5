#include "encoders/probe.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <exception>
#include <future>

#include "core/error.h"
#include "core/rng.h"
#include "encoders/probe_stats.h"
#include "tasks/registry.h"

namespace lagea::encoders {
namespace {

constexpr uint64_t kRandomPolicyStream = 2;  // Rng::derive stream of the probe's random policy

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double cpu_ms_since(std::clock_t start) {
  return 1000.0 * static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
}

// One full episode of the expert (rng null) or of uniform random actions.
ProbeEpisode run_episode(env::Environment& env, uint64_t seed, Rng* rng,
                         const ProbeConfig& config) {
  ProbeEpisode episode;
  env::Step step = env.reset(seed);
  std::vector<float> action(env.action_dim());
  while (true) {
    episode.frames.push_back(env.render(config.camera, config.size, config.size));
    episode.success.push_back(step.info.success);
    if (step.truncated) break;
    if (rng) {
      for (auto& a : action) a = static_cast<float>(rng->uniform(-1.0, 1.0));
    } else {
      action = env.expert_action();
    }
    step = env.step(action);
  }
  return episode;
}

// Mean and minimum over expert episodes of Spearman(similarity, step) up to the first success.
std::pair<double, double> progress_correlation(const std::vector<std::vector<double>>& sims,
                                               const std::vector<int>& goal_steps) {
  double sum = 0, worst = 1;
  for (size_t e = 0; e < sims.size(); ++e) {
    const int n = goal_steps[e] + 1;
    std::vector<double> steps(n);
    for (int t = 0; t < n; ++t) steps[t] = t;
    const double rho = spearman(std::span(sims[e]).first(n), steps);
    sum += rho;
    worst = std::min(worst, rho);
  }
  return {sum / sims.size(), worst};
}

struct SeedEpisodes {
  ProbeEpisode expert, random;
};

// Episode i of the probe: the expert's, then a random policy's, on seed env.seed + i.
SeedEpisodes run_seed(env::Environment& env, int i, const ProbeConfig& config) {
  const uint64_t seed = static_cast<uint64_t>(config.env.seed) + i;
  SeedEpisodes out;
  out.expert = run_episode(env, seed, nullptr, config);
  Rng rng = Rng::derive(seed, kRandomPolicyStream);
  out.random = run_episode(env, seed, &rng, config);
  return out;
}

// Worker w renders seeds w, w + workers, ... in its own environment (a renderer belongs to the
// thread that made it); every seed's episodes depend on its seed only.
std::vector<SeedEpisodes> run_seeds(const ProbeConfig& config, int workers) {
  std::vector<SeedEpisodes> out(config.episodes);
  auto work = [&](int w) {
    env::Environment env(config.env);
    for (int i = w; i < config.episodes; i += workers) out[i] = run_seed(env, i, config);
  };
  std::vector<std::future<void>> running;
  for (int w = 1; w < workers; ++w) running.push_back(std::async(std::launch::async, work, w));
  std::exception_ptr error;
  try {
    work(0);
  } catch (...) {
    error = std::current_exception();
  }
  for (auto& r : running) {
    try {
      r.get();
    } catch (...) {
      if (!error) error = std::current_exception();
    }
  }
  if (error) std::rethrow_exception(error);
  return out;
}

}  // namespace

ProbeData record_probe(const ProbeConfig& config, int workers) {
  if (config.episodes < 1) fail("probe episodes {} is invalid (expected >= 1)", config.episodes);
  if (config.size < 8 || config.size > 1024) {
    fail("probe size {} is invalid (expected 8..1024 pixels)", config.size);
  }
  if (workers < 1) fail("probe render workers {} is invalid (expected >= 1)", workers);
  ProbeData data;
  data.instruction =
      tasks::make_task(tasks::resolve_task_name(config.env.task).task)->info().instruction;
  const auto start = Clock::now();
  int64_t frames = 0;
  for (auto& [expert, random] : run_seeds(config, std::min(workers, config.episodes))) {
    frames += static_cast<int64_t>(expert.frames.size() + random.frames.size());
    const auto first = std::find(expert.success.begin(), expert.success.end(), true);
    if (first == expert.success.end() || first == expert.success.begin()) {
      ++data.skipped;  // no goal image, or success at reset: nothing to correlate
      continue;
    }
    const int goal_step = static_cast<int>(first - expert.success.begin());
    expert.goal = random.goal = static_cast<int>(data.goals.size());
    data.goals.push_back(expert.frames[goal_step]);
    data.goal_steps.push_back(goal_step);
    data.expert.push_back(std::move(expert));
    data.random.push_back(std::move(random));
  }
  data.render_ms_per_frame = ms_since(start) / frames;
  if (data.goals.empty()) {
    fail("probe: the expert of {} succeeded in none of {} episodes (no goal image)",
         config.env.task, config.episodes);
  }
  return data;
}

ProbeScore score_encoder(ImageEncoder& encoder, const ProbeData& data) {
  ProbeScore score{.spec = encoder.spec(), .dim = encoder.dim()};
  const auto start = Clock::now();
  const std::clock_t cpu_start = std::clock();
  const Embeddings goals = encoder.encode(data.goals);
  // similarity of every frame to its episode's goal, per episode
  auto similarities = [&](const std::vector<ProbeEpisode>& episodes) {
    std::vector<std::vector<double>> out;
    for (const auto& episode : episodes) {
      const Embeddings e = encoder.encode(episode.frames);
      score.frames += e.rows;
      std::vector<double> sims(e.rows);
      for (int t = 0; t < e.rows; ++t) sims[t] = cosine(e.row(t), goals.row(episode.goal));
      out.push_back(std::move(sims));
    }
    return out;
  };
  score.expert_similarity = similarities(data.expert);
  score.random_similarity = similarities(data.random);
  const auto& expert = score.expert_similarity;
  const auto& random = score.random_similarity;
  score.frames += goals.rows;
  score.ms_per_frame = ms_since(start) / score.frames;
  score.cpu_ms_per_frame = cpu_ms_since(cpu_start) / score.frames;

  std::tie(score.spearman, score.spearman_min) = progress_correlation(expert, data.goal_steps);
  std::vector<double> all;
  std::vector<bool> success;
  auto pool = [&](const std::vector<std::vector<double>>& sims,
                  const std::vector<ProbeEpisode>& episodes) {
    for (size_t e = 0; e < sims.size(); ++e) {
      all.insert(all.end(), sims[e].begin(), sims[e].end());
      success.insert(success.end(), episodes[e].success.begin(), episodes[e].success.end());
    }
  };
  pool(expert, data.expert);
  pool(random, data.random);
  score.auc = roc_auc(all, success);
  return score;
}

}  // namespace lagea::encoders
