// How the reward probe scores a per-step signal on held-out episodes of graded quality: does the
// episode's return under it rank episodes by quality and by task progress (Spearman), do its
// per-step values separate the steps of successful episodes from those of failed ones (ROC-AUC),
// does its discounted return (what SAC maximises) rank episodes by quality,
// and how much higher is it on success steps than on failure steps (the paper's discrimination
// gap, there for psi)? Per step, does it follow the task progress (what a potential should do)
// and the step's change of progress (what a delta reward should do)?
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace lagea::experiments {

// One held-out episode under one signal.
struct ScoredEpisode {
  double quality = 0;                 // 1 - epsilon
  double progress = 0;                // mean task progress (the dense oracle reward) over its steps
  std::vector<uint8_t> success;       // (T) the success test after each action
  std::vector<double> step_progress;  // (T) task progress after each action
  std::vector<double> signal;         // (T) the signal at each step
};

// NaN where a score is undefined (fewer than two episodes, one outcome only, no success step).
struct SignalScore {
  std::string signal;
  int episodes = 0;
  double spearman_quality = 0;   // episode return vs quality level
  double spearman_progress = 0;  // episode return vs mean task progress
  // sum of discount^t x signal_t vs quality: a potential-based delta's plateau bias
  // ((discount - 1) phi per step) cancels here, as it does in the critic's target
  double spearman_quality_discounted = 0;
  double auc = 0;            // per-step value: steps of episodes with a success vs without
  double gap = 0;            // mean on success steps minus mean on failure steps
  double step_progress = 0;  // Spearman over steps: value vs task progress after the action
  double step_delta = 0;     // Spearman over steps t >= 1: value vs progress(t) - progress(t-1)
};

// `discount` is the learner's (sac.gamma). Throws lagea::Error when an episode's signal, success
// and progress lengths differ, or when the discount is not in (0, 1].
SignalScore score_signal(const std::string& signal, const std::vector<ScoredEpisode>& episodes,
                         double discount);

}  // namespace lagea::experiments
