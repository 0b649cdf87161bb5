// The reward probe's scores on hand-built episodes, each value computed by hand.
#include "experiments/probe_scores.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/error.h"
#include "experiments/reward_probe.h"

namespace lagea::experiments {
namespace {

// Three episodes, best first: returns 6, 3, 1; the last never succeeds.
// Per-step progress rises with the signal except in the last episode's last step.
std::vector<ScoredEpisode> graded() {
  return {{1.0, 0.9, {0, 1, 1}, {0.5, 1.0, 1.2}, {1, 2, 3}},
          {0.5, 0.5, {0, 0, 1}, {0.0, 0.4, 1.1}, {0, 1, 2}},
          {0.0, 0.1, {0, 0, 0}, {0.1, 0.2, 0.0}, {0, 0, 1}}};
}

TEST(ProbeScores, HandComputedValues) {
  SignalScore s = score_signal("x", graded(), 1.0);
  EXPECT_EQ(s.signal, "x");
  EXPECT_EQ(s.episodes, 3);
  EXPECT_DOUBLE_EQ(s.spearman_quality, 1.0);
  EXPECT_DOUBLE_EQ(s.spearman_progress, 1.0);
  // steps of succeeding episodes {1,2,3,0,1,2} against the failed one's {0,0,1}: 15 of 18 pairs
  EXPECT_NEAR(s.auc, 15.0 / 18.0, 1e-12);
  // success steps {2,3,2}, failure steps {1,0,1,0,0,1}
  EXPECT_NEAR(s.gap, 7.0 / 3.0 - 0.5, 1e-12);
  // Pearson of average ranks, worked out separately: steps' values 1 2 3 0 1 2 0 0 1 against
  // progress .5 1 1.2 0 .4 1.1 .1 .2 0; then t >= 1: values 2 3 1 2 0 1 against the progress
  // changes .5 .2 .4 .7 .1 -.2
  EXPECT_NEAR(s.step_progress, 0.835288, 1e-6);
  EXPECT_NEAR(s.step_delta, 0.500216, 1e-6);
  // a discount of 1 is the plain return; at 0.5 the returns 2.75, 1, 0.25 keep their order
  EXPECT_DOUBLE_EQ(s.spearman_quality_discounted, 1.0);
  EXPECT_DOUBLE_EQ(score_signal("x", graded(), 0.5).spearman_quality_discounted, 1.0);
}

// A potential-based delta gamma phi(t+1) - phi(t) over 30 steps: the expert's potential jumps
// from -1 to 1 at once and stays, the failure's stays at -1. Each plateau step pays
// (gamma - 1) phi, so the plain sums rank the expert lower (1.9 - 29 x 0.1 = -1 against
// 30 x 0.1 = 3), while the discounted sums telescope to gamma^30 phi(30) - phi(0):
// 1 + 0.9^30 for the expert against 1 - 0.9^30.
TEST(ProbeScores, TheDiscountedReturnCancelsAPotentialDeltasPlateauBias) {
  const double gamma = 0.9;
  auto episode = [&](double quality, double phi_after_first_step) {
    ScoredEpisode e{quality, quality, std::vector<uint8_t>(30, 0), std::vector<double>(30, 0), {}};
    double phi = -1;
    for (int t = 0; t < 30; ++t) {
      double next = t == 0 ? phi_after_first_step : phi;
      e.signal.push_back(gamma * next - phi);
      phi = next;
    }
    return e;
  };
  std::vector<ScoredEpisode> episodes = {episode(1.0, 1.0), episode(0.0, -1.0)};
  SignalScore s = score_signal("r_goal", episodes, gamma);
  EXPECT_DOUBLE_EQ(s.spearman_quality, -1.0);
  EXPECT_DOUBLE_EQ(s.spearman_quality_discounted, 1.0);
  EXPECT_THROW(score_signal("r_goal", episodes, 0.0), Error);
  EXPECT_THROW(score_signal("r_goal", episodes, 1.5), Error);
}

TEST(ProbeScores, AReversedSignalRanksBackwards) {
  auto episodes = graded();
  for (auto& e : episodes) {
    for (auto& x : e.signal) x = -x;
  }
  SignalScore s = score_signal("minus", episodes, 1.0);
  EXPECT_DOUBLE_EQ(s.spearman_quality, -1.0);
  EXPECT_NEAR(s.auc, 3.0 / 18.0, 1e-12);
  EXPECT_NEAR(s.gap, -(7.0 / 3.0 - 0.5), 1e-12);
}

TEST(ProbeScores, UndefinedScoresAreNaN) {
  auto episodes = graded();
  episodes.pop_back();  // every episode left succeeds: no failed episode to separate from
  EXPECT_TRUE(std::isnan(score_signal("x", episodes, 1.0).auc));
  episodes.resize(1);
  SignalScore one = score_signal("x", episodes, 1.0);
  EXPECT_TRUE(std::isnan(one.spearman_quality));
  EXPECT_TRUE(std::isnan(one.spearman_progress));
  std::vector<ScoredEpisode> never = {{1.0, 0.2, {0, 0}, {0, 0}, {1, 2}},
                                      {0.0, 0.1, {0, 0}, {0, 0}, {0, 1}}};
  EXPECT_TRUE(std::isnan(score_signal("x", never, 1.0).gap));  // no success step
}

TEST(ProbeScores, ALengthMismatchIsAnError) {
  auto episodes = graded();
  episodes[1].signal.pop_back();
  EXPECT_THROW(score_signal("x", episodes, 1.0), Error);
}

TEST(ProbeVariants, EveryVariantsOverridesAreValidAndNamesAreUnique) {
  std::set<std::string> names;
  for (const auto& v : probe_variants()) {
    EXPECT_TRUE(names.insert(v.name).second) << v.name;
    RunConfig c;
    c.train.method = v.method;
    EXPECT_NO_THROW(configure(c, "", v.sets)) << v.name;
  }
  try {
    find_probe_variant("lagea/no-keyframes");
    FAIL() << "an unknown variant was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'lagea/no-key-frames'"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace lagea::experiments
