#include "experiments/report_stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/error.h"

namespace lagea::experiments {
namespace {

TEST(ReportStats, InterquartileMeanOfKnownSets) {
  // n a multiple of 4: the middle half is whole values, scipy.stats.trim_mean(x, 0.25)
  EXPECT_DOUBLE_EQ(interquartile_mean(std::vector<double>{8, 1, 7, 2, 6, 3, 5, 4}), 4.5);
  EXPECT_DOUBLE_EQ(interquartile_mean(std::vector<double>{1, 2, 3, 100}), 2.5);
  // n = 6: the middle half [1.5, 4.5) takes half of the 2nd and 5th values, all of the 3rd and
  // 4th: (0.5*0 + 0 + 1 + 0.5*2) / 3 (scipy, cutting whole values, would give 0.75)
  EXPECT_NEAR(interquartile_mean(std::vector<double>{10, 0, 2, 0, 1, 0}), 2.0 / 3, 1e-12);
  // n = 5: [1.25, 3.75): 0.75*2 + 3 + 0.75*4 over 2.5
  EXPECT_NEAR(interquartile_mean(std::vector<double>{1, 2, 3, 4, 50}), 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(interquartile_mean(std::vector<double>{0.25}), 0.25);
  EXPECT_TRUE(std::isnan(interquartile_mean(std::vector<double>{})));
}

TEST(ReportStats, MeanAndPopulationStd) {
  EXPECT_DOUBLE_EQ(mean(std::vector<double>{0, 1, 1, 0}), 0.5);
  EXPECT_DOUBLE_EQ(population_std(std::vector<double>{0, 1}), 0.5);
  EXPECT_NEAR(population_std(std::vector<double>{1, 0, 0}), std::sqrt(2.0) / 3, 1e-12);
}

TEST(ReportStats, StratifiedBootstrapResamplesWithinEachTask) {
  // every resample keeps one task all 0 and the other all 1, so the pooled mean is always
  // 0.5: a bootstrap over the pooled runs would move it
  TaskScores scores = {{0, 0, 0}, {1, 1, 1}};
  Rng rng(1);
  Interval i = stratified_bootstrap(scores, mean, {500, 0.95}, rng);
  EXPECT_DOUBLE_EQ(i.point, 0.5);
  EXPECT_DOUBLE_EQ(i.lo, 0.5);
  EXPECT_DOUBLE_EQ(i.hi, 0.5);
  // seeds vary within a task: the interval opens around the point
  TaskScores varied = {{0, 1, 0, 1}, {1, 1, 1, 1}};
  Interval v = stratified_bootstrap(varied, mean, {500, 0.95}, rng);
  EXPECT_DOUBLE_EQ(v.point, 0.75);
  EXPECT_LT(v.lo, 0.75);
  EXPECT_GT(v.hi, 0.75);
  EXPECT_GE(v.lo, 0.5);  // no resample pools fewer than the second task's four 1s
}

TEST(ReportStats, BootstrapIsDeterministicForASeed) {
  TaskScores scores = {{0.1, 0.5, 0.9}, {0.2, 0.3}};
  Rng a(7), b(7), c(8);
  Interval x = stratified_bootstrap(scores, interquartile_mean, {300, 0.95}, a);
  Interval y = stratified_bootstrap(scores, interquartile_mean, {300, 0.95}, b);
  Interval z = stratified_bootstrap(scores, interquartile_mean, {300, 0.95}, c);
  EXPECT_EQ(x.lo, y.lo);
  EXPECT_EQ(x.hi, y.hi);
  EXPECT_TRUE(x.lo != z.lo || x.hi != z.hi);
}

// 5 tasks of 10 seeds, N(mu_t, 0.1) with mu_t symmetric about 0.5: the true mean of task means
// and the true IQM of the pooled (symmetric) mixture are both 0.5.
TaskScores synthetic_draw(Rng& rng) {
  TaskScores scores;
  for (double mu : {0.3, 0.4, 0.5, 0.6, 0.7}) {
    std::vector<double> seeds;
    for (int s = 0; s < 10; ++s) seeds.push_back(rng.normal(mu, 0.1));
    scores.push_back(seeds);
  }
  return scores;
}

TEST(ReportStats, NinetyFivePercentCisCoverTheTrueValueInRoughly95PercentOfDraws) {
  Rng data(2026), boot(17);
  int mean_covered = 0, iqm_covered = 0;
  const int draws = 200;
  for (int d = 0; d < draws; ++d) {
    TaskScores scores = synthetic_draw(data);
    Interval m = stratified_bootstrap(scores, mean, {1000, 0.95}, boot);
    Interval q = stratified_bootstrap(scores, interquartile_mean, {1000, 0.95}, boot);
    mean_covered += m.lo <= 0.5 && 0.5 <= m.hi;
    iqm_covered += q.lo <= 0.5 && 0.5 <= q.hi;
  }
  std::printf("95 %% CIs covering the truth: mean %d, IQM %d of %d draws\n", mean_covered,
              iqm_covered, draws);
  EXPECT_GE(mean_covered, 180) << mean_covered << " of " << draws;
  EXPECT_LE(mean_covered, 198) << mean_covered << " of " << draws;
  EXPECT_GE(iqm_covered, 180) << iqm_covered << " of " << draws;
  EXPECT_LE(iqm_covered, 198) << iqm_covered << " of " << draws;
}

TEST(ReportStats, ProbabilityOfImprovementIsMannWhitneyPerTaskAveraged) {
  // task 1: x {1, 0} vs y {0, 0}: two wins and two ties of four pairs = 0.75;
  // task 2: x {0.5} vs y {0.2, 0.8}: one win of two = 0.5
  TaskScores x = {{1, 0}, {0.5}}, y = {{0, 0}, {0.2, 0.8}};
  EXPECT_DOUBLE_EQ(probability_of_improvement(x, y), 0.625);
  EXPECT_DOUBLE_EQ(probability_of_improvement(y, x), 0.375);
  // a task missing on one side is skipped
  TaskScores x3 = {{1, 0}, {0.5}, {}}, y3 = {{0, 0}, {0.2, 0.8}, {1}};
  EXPECT_DOUBLE_EQ(probability_of_improvement(x3, y3), 0.625);
  Rng rng(3);
  Interval i = probability_of_improvement_ci(x, y, {500, 0.95}, rng);
  EXPECT_DOUBLE_EQ(i.point, 0.625);
  EXPECT_LE(i.lo, 0.625);
  EXPECT_GE(i.hi, 0.625);
  EXPECT_GE(i.lo, 0.25);  // the worst resample: task 1 all ties (0.5), task 2 a loss (0)
}

TEST(ReportStats, PerformanceProfileCountsRunsStrictlyAboveEachThreshold) {
  TaskScores scores = {{0, 0.5}, {1, 1}};
  std::vector<double> tau = {0, 0.5, 0.99, 1};
  Rng rng(4);
  auto profile = performance_profile(scores, tau, {200, 0.95}, rng);
  ASSERT_EQ(profile.size(), 4u);
  EXPECT_DOUBLE_EQ(profile[0].point, 0.75);
  EXPECT_DOUBLE_EQ(profile[1].point, 0.5);
  EXPECT_DOUBLE_EQ(profile[2].point, 0.5);
  EXPECT_DOUBLE_EQ(profile[3].point, 0.0);
  // task 2's runs are always above 0.99; task 1 adds none, one or both of its two
  EXPECT_DOUBLE_EQ(profile[2].lo, 0.5);
  EXPECT_DOUBLE_EQ(profile[0].hi, 1.0);
  EXPECT_DOUBLE_EQ(profile[0].lo, 0.5);
}

TEST(ReportStats, ConvergedAtTheFirstOfKEvaluationsInARowAtTheThreshold) {
  ConvergenceRule rule{0.8, 3};
  EXPECT_EQ(converged_at(std::vector<double>{0, 1, 1, 0, 1, 0.8, 1, 0}, rule), 4);
  EXPECT_EQ(converged_at(std::vector<double>{0, 1, 1}, rule), -1);  // a streak cut by the end
  EXPECT_EQ(converged_at(std::vector<double>{1, 1}, rule), -1);
  EXPECT_EQ(converged_at(std::vector<double>{0.5, 0.9}, ConvergenceRule{0.8, 1}), 1);
  EXPECT_EQ(converged_at(std::vector<double>{}, rule), -1);
}

TEST(ReportStats, RefusesABadBootstrap) {
  Rng rng(0);
  EXPECT_THROW(stratified_bootstrap({{1}}, mean, {0, 0.95}, rng), Error);
  EXPECT_THROW(stratified_bootstrap({{1}}, mean, {10, 1.5}, rng), Error);
}

}  // namespace
}  // namespace lagea::experiments
