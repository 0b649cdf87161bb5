#include "env/rollout.h"

#include <memory>

#include "core/error.h"
#include "env/video.h"

namespace lagea::env {
namespace {

constexpr uint64_t kRandomPolicyStream = 1;  // Rng::derive stream of the random policy

// The mean of one field over the episodes (0 when there are none).
template <class Field>
double mean_over(const std::vector<EpisodeResult>& episodes, Field EpisodeResult::*field) {
  double sum = 0;
  for (const auto& e : episodes) sum += e.*field;
  return episodes.empty() ? 0.0 : sum / episodes.size();
}

}  // namespace

double RolloutSummary::any_rate() const { return mean_over(episodes, &EpisodeResult::any_success); }

double RolloutSummary::final_rate() const {
  return mean_over(episodes, &EpisodeResult::final_success);
}

double RolloutSummary::mean_first_success() const {
  double sum = 0;
  int n = 0;
  for (const auto& e : episodes) {
    if (e.first_success > 0) sum += e.first_success, ++n;
  }
  return n ? sum / n : -1.0;
}

double RolloutSummary::mean_progress() const {
  return mean_over(episodes, &EpisodeResult::mean_progress);
}

double RolloutSummary::final_progress() const {
  return mean_over(episodes, &EpisodeResult::final_progress);
}

RolloutSummary rollout(Environment& env, const RolloutOptions& options,
                       const std::function<void(int, const EpisodeResult&)>& on_episode) {
  if (options.policy != "expert" && options.policy != "random") {
    fail("--policy '{}' is invalid (expected expert or random)", options.policy);
  }
  if (options.episodes < 1) fail("--episodes {} is invalid (expected >= 1)", options.episodes);
  Rng policy_rng = Rng::derive(options.seed, kRandomPolicyStream);
  std::unique_ptr<GifWriter> video;
  if (!options.video.empty()) {
    video = std::make_unique<GifWriter>(options.video, options.video_size, options.video_size,
                                        100 * options.video_every / 80);
  }
  auto record = [&] {
    if (video) video->add(env.render(options.camera, options.video_size, options.video_size));
  };
  RolloutSummary summary;
  std::vector<float> action(env.action_dim());
  for (int i = 0; i < options.episodes; ++i) {
    Step step = env.reset(options.seed + i);
    record();
    EpisodeResult result;
    while (!step.truncated) {
      if (options.policy == "expert") {
        action = env.expert_action();
      } else {
        for (auto& a : action) a = static_cast<float>(policy_rng.uniform(-1.0, 1.0));
      }
      step = env.step(action);
      if (step.info.success && result.first_success < 0) {
        result.first_success = step.info.elapsed_steps;
      }
      result.any_success |= step.info.success;
      result.mean_progress += step.progress;
      if (step.info.elapsed_steps % options.video_every == 0) record();
    }
    result.final_success = step.info.success;
    result.final_progress = step.progress;
    result.mean_progress /= step.info.elapsed_steps;
    summary.episodes.push_back(result);
    if (on_episode) on_episode(i, result);
  }
  if (video) video->close();
  return summary;
}

}  // namespace lagea::env
