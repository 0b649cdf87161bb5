#include "encoders/probe_stats.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace lagea::encoders {
namespace {

TEST(AverageRanks, TiesShareTheirMeanRank) {
  std::vector<double> v = {10, 20, 10, 30, 10};
  EXPECT_EQ(average_ranks(v), (std::vector<double>{2, 4, 2, 5, 2}));
}

TEST(Spearman, MonotoneTransformsGivePlusOrMinusOne) {
  std::vector<double> t = {0, 1, 2, 3, 4, 5};
  std::vector<double> up, down;
  for (double x : t) {
    up.push_back(std::exp(x));
    down.push_back(-x * x * x);
  }
  EXPECT_DOUBLE_EQ(spearman(t, up), 1.0);
  EXPECT_DOUBLE_EQ(spearman(t, down), -1.0);
}

TEST(Spearman, MatchesTheTextbookFormulaWithoutTies) {
  // rho = 1 - 6 sum d^2 / (n (n^2 - 1)); ranks of y: 2 1 4 3 5 -> sum d^2 = 4
  std::vector<double> x = {1, 2, 3, 4, 5}, y = {0.2, 0.1, 0.4, 0.3, 0.5};
  EXPECT_NEAR(spearman(x, y), 1.0 - 6.0 * 4 / (5 * 24), 1e-12);
}

TEST(Spearman, TiesUsePearsonOnAverageRanks) {
  // y ranks 1.5 1.5 3 4; x ranks 1 2 3 4 -> Pearson by hand = 0.9486833
  std::vector<double> x = {1, 2, 3, 4}, y = {5, 5, 6, 7};
  EXPECT_NEAR(spearman(x, y), 3.0 / std::sqrt(5.0 * 2.0), 1e-9);
}

TEST(Spearman, ConstantSeriesHasNoCorrelation) {
  std::vector<double> x = {1, 2, 3}, y = {4, 4, 4};
  EXPECT_EQ(spearman(x, y), 0.0);
  EXPECT_THROW(spearman(x, std::vector<double>{1, 2}), Error);
  EXPECT_THROW(spearman(std::vector<double>{1}, std::vector<double>{1}), Error);
}

TEST(RocAuc, PerfectInvertedAndTied) {
  std::vector<double> s = {0.1, 0.2, 0.8, 0.9};
  std::vector<bool> y = {false, false, true, true};
  EXPECT_DOUBLE_EQ(roc_auc(s, y), 1.0);
  EXPECT_DOUBLE_EQ(roc_auc(s, std::vector<bool>{true, true, false, false}), 0.0);
  EXPECT_DOUBLE_EQ(roc_auc(std::vector<double>{1, 1, 1, 1}, y), 0.5);
}

TEST(RocAuc, CountsPairsWithTiesAsHalf) {
  // positives {0.5, 0.7}, negatives {0.3, 0.5, 0.9}: pairs won 1 + 0.5 + 0 + 1 + 1 + 0 = 3.5 of 6
  std::vector<double> s = {0.5, 0.7, 0.3, 0.5, 0.9};
  std::vector<bool> y = {true, true, false, false, false};
  EXPECT_NEAR(roc_auc(s, y), 3.5 / 6.0, 1e-12);
}

TEST(RocAuc, NeedsBothClasses) {
  std::vector<double> s = {0.1, 0.2};
  EXPECT_THROW(roc_auc(s, std::vector<bool>{true, true}), Error);
  EXPECT_THROW(roc_auc(s, std::vector<bool>{true}), Error);
}

}  // namespace
}  // namespace lagea::encoders
