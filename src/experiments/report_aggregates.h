// What the report computes over a benchmark's runs with confidence intervals (report_stats.h):
// each method's IQM and mean over all task x seed runs, the probability that one method improves
// on another, performance profiles, and learning curves per task, each with its table.
#pragma once

#include <string>
#include <vector>

#include "experiments/report_document.h"
#include "experiments/report_scores.h"

namespace lagea::experiments {

struct MethodAggregate {
  std::string method;
  size_t runs = 0;  // finished task x seed runs pooled
  Interval iqm, mean;
};
std::vector<MethodAggregate> method_aggregates(const Benchmark& b, Protocol p,
                                               const BootstrapOptions& o, Rng& rng);
// "| Method | runs | IQM [95 % CI] | mean [95 % CI] |", success in %.
Table aggregate_table(const std::vector<MethodAggregate>& aggregates);

struct Improvement {
  std::string x, y;
  Interval p;  // P(x > y)
};
// P(x > y) for every ordered pair of methods x != y, in the benchmark's method order.
std::vector<Improvement> improvements(const Benchmark& b, Protocol p, const BootstrapOptions& o,
                                      Rng& rng);
// Rows x, columns y: "0.62 [0.40, 0.80]"; "–" on the diagonal and where no task has both.
Table improvement_table(const Benchmark& b, const std::vector<Improvement>& improvements);

struct Profile {
  std::string method;
  std::vector<double> thresholds;
  std::vector<Interval> fraction;  // of runs with a score above each threshold
};
std::vector<Profile> profiles(const Benchmark& b, Protocol p, const std::vector<double>& thresholds,
                              const BootstrapOptions& o, Rng& rng);
// Rows methods, columns thresholds: "0.50 [0.25, 0.75]".
Table profile_table(const std::vector<Profile>& profiles);

// One method's success on one task against env steps: the mean over its seeds at each
// evaluation step, with the bootstrap CI of that mean over seeds.
struct LearningCurve {
  std::string task, method;
  std::vector<double> step;
  std::vector<Interval> success;
  std::vector<int> seeds;  // how many seeds were evaluated at each step
};
std::vector<LearningCurve> learning_curves(const Benchmark& b, Protocol p,
                                           const BootstrapOptions& o, Rng& rng);

// How many seeds a curve averages, where that changes as runs stop early: "2 seeds",
// "2 seeds to 140k, then 1"; "1–3 seeds" when it changes more than twice.
std::string seeds_text(const LearningCurve& c);

}  // namespace lagea::experiments
