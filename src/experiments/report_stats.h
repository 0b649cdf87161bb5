// Statistics of a learning benchmark's scores, as rliable defines them (Agarwal et al., "Deep RL
// at the edge of the statistical precipice", 2021): the interquartile mean, the stratified
// bootstrap's confidence intervals, the probability of improvement and performance profiles;
// and when a run converged. Scores are per task, each task a list of one score per seed:
// (tasks x seeds), seeds may differ in number between tasks.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "core/rng.h"

namespace lagea::experiments {

using TaskScores = std::vector<std::vector<double>>;  // (tasks x seeds)

double mean(std::span<const double> x);
// The population std (the paper's tables divide by n).
double population_std(std::span<const double> x);
// The mean of the middle 50 % of `x`: 25 % trimmed each side, the values at the two cuts
// weighted by the fraction of them inside (so n need not be a multiple of 4; where it is, this
// is scipy.stats.trim_mean(x, 0.25), rliable's IQM). NaN for an empty x.
double interquartile_mean(std::span<const double> x);

// A statistic of all task x seed scores pooled.
using PooledStatistic = std::function<double(std::span<const double>)>;

struct Interval {
  double point = 0, lo = 0, hi = 0;  // the statistic on the data, and its CI's ends
};

struct BootstrapOptions {
  int reps = 2000;           // resamples (rliable: 50k); 2k keeps a report of many runs quick
  double confidence = 0.95;  // two-sided percentile interval
};

// The statistic on the pooled scores with its percentile CI over `reps` stratified bootstrap
// resamples: each task's seeds drawn with replacement, as many as it has.
Interval stratified_bootstrap(const TaskScores& scores, const PooledStatistic& statistic,
                              const BootstrapOptions& options, Rng& rng);

// P(X > Y): the mean over tasks of the Mann-Whitney U statistic of X's seeds against Y's over
// m n, a tie counted 1/2. Tasks missing on either side are skipped; NaN when none is left.
double probability_of_improvement(const TaskScores& x, const TaskScores& y);
// ... with its CI: both sides resampled by the stratified bootstrap, independently.
Interval probability_of_improvement_ci(const TaskScores& x, const TaskScores& y,
                                       const BootstrapOptions& options, Rng& rng);

// The fraction of pooled runs whose score is above each threshold (rliable: score > tau), with
// its CI band by the stratified bootstrap; one Interval per threshold.
std::vector<Interval> performance_profile(const TaskScores& scores,
                                          std::span<const double> thresholds,
                                          const BootstrapOptions& options, Rng& rng);

struct ConvergenceRule {
  double threshold = 0.8;  // success rate an evaluation must reach
  int evaluations = 3;     // consecutive evaluations at or above it (one lucky episode is not it)
};

// The index of the first evaluation from which `success` stays >= rule.threshold for
// rule.evaluations evaluations in a row; -1 if it never does (fewer left counts as not).
int64_t converged_at(std::span<const double> success, const ConvergenceRule& rule);

}  // namespace lagea::experiments
