#include "experiments/report_stats.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace lagea::experiments {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<double> pooled(const TaskScores& scores) {
  std::vector<double> all;
  for (const auto& task : scores) all.insert(all.end(), task.begin(), task.end());
  return all;
}

// One stratified resample: each task's seeds drawn with replacement, as many as it has.
TaskScores resample(const TaskScores& scores, Rng& rng) {
  TaskScores out(scores.size());
  for (size_t t = 0; t < scores.size(); ++t) {
    const auto& seeds = scores[t];
    out[t].reserve(seeds.size());
    for (size_t i = 0; i < seeds.size(); ++i) {
      out[t].push_back(seeds[rng.integer(0, static_cast<int64_t>(seeds.size()) - 1)]);
    }
  }
  return out;
}

// The q-quantile of sorted values, interpolated linearly between order statistics (numpy's
// default, which rliable's percentile intervals use).
double quantile(const std::vector<double>& sorted, double q) {
  double pos = q * static_cast<double>(sorted.size() - 1);
  size_t i = static_cast<size_t>(pos);
  if (i + 1 >= sorted.size()) return sorted.back();
  return sorted[i] + (pos - static_cast<double>(i)) * (sorted[i + 1] - sorted[i]);
}

// The percentile interval of `draws` around `point`.
Interval percentile_interval(double point, std::vector<double> draws, double confidence) {
  std::sort(draws.begin(), draws.end());
  double tail = (1 - confidence) / 2;
  return {point, quantile(draws, tail), quantile(draws, 1 - tail)};
}

void check_options(const BootstrapOptions& o) {
  if (o.reps < 1) fail("bootstrap reps {} must be at least 1", o.reps);
  if (!(o.confidence > 0 && o.confidence < 1)) {
    fail("bootstrap confidence {} must be in (0, 1)", o.confidence);
  }
}

// Mann-Whitney U of x against y over m n: pairs with x > y, ties 1/2.
double pairwise_win_rate(const std::vector<double>& x, const std::vector<double>& y) {
  double wins = 0;
  for (double a : x) {
    for (double b : y) wins += a > b ? 1.0 : a == b ? 0.5 : 0.0;
  }
  return wins / static_cast<double>(x.size() * y.size());
}

}  // namespace

double mean(std::span<const double> x) {
  if (x.empty()) return kNaN;
  double sum = 0;
  for (double v : x) sum += v;
  return sum / static_cast<double>(x.size());
}

double population_std(std::span<const double> x) {
  if (x.empty()) return kNaN;
  double m = mean(x), sum = 0;
  for (double v : x) sum += (v - m) * (v - m);
  return std::sqrt(sum / static_cast<double>(x.size()));
}

double interquartile_mean(std::span<const double> x) {
  if (x.empty()) return kNaN;
  std::vector<double> sorted(x.begin(), x.end());
  std::sort(sorted.begin(), sorted.end());
  // value i covers [i, i+1) of [0, n); the middle half is [n/4, 3n/4)
  const double n = static_cast<double>(sorted.size()), lo = n / 4, hi = 3 * n / 4;
  double sum = 0;
  for (size_t i = 0; i < sorted.size(); ++i) {
    double inside = std::min(hi, i + 1.0) - std::max(lo, static_cast<double>(i));
    if (inside > 0) sum += inside * sorted[i];
  }
  return sum / (hi - lo);
}

Interval stratified_bootstrap(const TaskScores& scores, const PooledStatistic& statistic,
                              const BootstrapOptions& options, Rng& rng) {
  check_options(options);
  std::vector<double> draws;
  draws.reserve(options.reps);
  for (int r = 0; r < options.reps; ++r) draws.push_back(statistic(pooled(resample(scores, rng))));
  return percentile_interval(statistic(pooled(scores)), std::move(draws), options.confidence);
}

double probability_of_improvement(const TaskScores& x, const TaskScores& y) {
  LAGEA_CHECK(x.size() == y.size());
  double sum = 0;
  int tasks = 0;
  for (size_t t = 0; t < x.size(); ++t) {
    if (x[t].empty() || y[t].empty()) continue;
    sum += pairwise_win_rate(x[t], y[t]);
    ++tasks;
  }
  return tasks ? sum / tasks : kNaN;
}

Interval probability_of_improvement_ci(const TaskScores& x, const TaskScores& y,
                                       const BootstrapOptions& options, Rng& rng) {
  check_options(options);
  std::vector<double> draws;
  draws.reserve(options.reps);
  for (int r = 0; r < options.reps; ++r) {
    TaskScores rx = resample(x, rng), ry = resample(y, rng);
    draws.push_back(probability_of_improvement(rx, ry));
  }
  return percentile_interval(probability_of_improvement(x, y), std::move(draws),
                             options.confidence);
}

std::vector<Interval> performance_profile(const TaskScores& scores,
                                          std::span<const double> thresholds,
                                          const BootstrapOptions& options, Rng& rng) {
  check_options(options);
  auto fraction_above = [](std::span<const double> runs, double tau) {
    double n = 0;
    for (double v : runs) n += v > tau;
    return runs.empty() ? kNaN : n / static_cast<double>(runs.size());
  };
  // one set of resamples for every threshold, so the band is one curve's band
  std::vector<std::vector<double>> draws(thresholds.size());
  for (int r = 0; r < options.reps; ++r) {
    std::vector<double> runs = pooled(resample(scores, rng));
    for (size_t i = 0; i < thresholds.size(); ++i) {
      draws[i].push_back(fraction_above(runs, thresholds[i]));
    }
  }
  std::vector<Interval> out;
  const std::vector<double> all = pooled(scores);
  for (size_t i = 0; i < thresholds.size(); ++i) {
    out.push_back(percentile_interval(fraction_above(all, thresholds[i]), std::move(draws[i]),
                                      options.confidence));
  }
  return out;
}

int64_t converged_at(std::span<const double> success, const ConvergenceRule& rule) {
  const int64_t n = static_cast<int64_t>(success.size());
  int64_t streak = 0;
  for (int64_t i = 0; i < n; ++i) {
    streak = success[i] >= rule.threshold ? streak + 1 : 0;
    if (streak >= rule.evaluations) return i - rule.evaluations + 1;
  }
  return -1;
}

}  // namespace lagea::experiments
