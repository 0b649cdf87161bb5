#include "experiments/probe_scores.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/error.h"
#include "encoders/probe_stats.h"

namespace lagea::experiments {
namespace {

double mean(const std::vector<double>& values) {
  if (values.empty()) return NAN;
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

double discounted_sum(const std::vector<double>& values, double discount) {
  double sum = 0, weight = 1;
  for (double x : values) {
    sum += weight * x;
    weight *= discount;
  }
  return sum;
}

}  // namespace

SignalScore score_signal(const std::string& signal, const std::vector<ScoredEpisode>& episodes,
                         double discount) {
  if (!(discount > 0 && discount <= 1)) fail("discount {} is not in (0, 1]", discount);
  SignalScore s{.signal = signal, .episodes = static_cast<int>(episodes.size())};
  std::vector<double> returns, discounted, quality, progress, values, on_success, on_failure;
  std::vector<double> step_progress, deltas, delta_values;
  std::vector<bool> succeeded;  // per step: its episode had a success step
  for (const auto& e : episodes) {
    if (e.signal.size() != e.success.size() || e.step_progress.size() != e.success.size()) {
      fail("signal '{}': {} values and {} progress values for an episode of {} steps", signal,
           e.signal.size(), e.step_progress.size(), e.success.size());
    }
    returns.push_back(std::accumulate(e.signal.begin(), e.signal.end(), 0.0));
    discounted.push_back(discounted_sum(e.signal, discount));
    quality.push_back(e.quality);
    progress.push_back(e.progress);
    bool any = std::any_of(e.success.begin(), e.success.end(), [](uint8_t x) { return x != 0; });
    for (size_t t = 0; t < e.signal.size(); ++t) {
      values.push_back(e.signal[t]);
      succeeded.push_back(any);
      (e.success[t] ? on_success : on_failure).push_back(e.signal[t]);
      step_progress.push_back(e.step_progress[t]);
      if (t == 0) continue;
      deltas.push_back(e.step_progress[t] - e.step_progress[t - 1]);
      delta_values.push_back(e.signal[t]);
    }
  }
  bool ranks = episodes.size() >= 2;
  s.spearman_quality = ranks ? encoders::spearman(returns, quality) : NAN;
  s.spearman_progress = ranks ? encoders::spearman(returns, progress) : NAN;
  s.spearman_quality_discounted = ranks ? encoders::spearman(discounted, quality) : NAN;
  bool both = std::count(succeeded.begin(), succeeded.end(), true) > 0 &&
              std::count(succeeded.begin(), succeeded.end(), false) > 0;
  s.auc = both ? encoders::roc_auc(values, succeeded) : NAN;
  s.gap = mean(on_success) - mean(on_failure);
  s.step_progress = values.size() >= 2 ? encoders::spearman(values, step_progress) : NAN;
  s.step_delta = deltas.size() >= 2 ? encoders::spearman(delta_values, deltas) : NAN;
  return s;
}

}  // namespace lagea::experiments
