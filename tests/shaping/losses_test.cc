// Alignment and ranking losses against formulas written out independently with doubles.
#include "shaping/losses.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>
#include <vector>

namespace lagea::shaping {
namespace {

using Mat = std::vector<std::vector<double>>;

at::Tensor to_tensor(const Mat& m) {
  at::Tensor t = torch::zeros({static_cast<int64_t>(m.size()), static_cast<int64_t>(m[0].size())});
  for (size_t i = 0; i < m.size(); ++i)
    for (size_t j = 0; j < m[0].size(); ++j) t[i][j] = m[i][j];
  return t;
}

at::Tensor vec(std::vector<float> v) { return torch::tensor(v); }

// Unit vectors in the plane at the given angles.
Mat unit(std::vector<double> angles) {
  Mat m;
  for (double a : angles) m.push_back({std::cos(a), std::sin(a)});
  return m;
}

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  return a[0] * b[0] + a[1] * b[1];
}

double log_sum_exp(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += std::exp(v);
  return std::log(s);
}

TEST(RowWeights, KeyWeightTimesGoalProximityUnitMean) {
  // proximity (cos + 1) / 2 = 1 and 0.5 -> factors 1 and 0.75 -> u = (1, 2.25) / 1.625
  at::Tensor z = to_tensor({{1, 0}, {0, 1}});
  at::Tensor u = row_weights(vec({1, 3}), z, vec({1, 0}), 3.0);
  EXPECT_NEAR(u[0].item<float>(), 1.0 / 1.625, 1e-5);
  EXPECT_NEAR(u[1].item<float>(), 2.25 / 1.625, 1e-5);
  EXPECT_FALSE(u.requires_grad());
}

TEST(RowWeights, ClippedAtThree) {
  at::Tensor z = to_tensor({{1, 0}, {1, 0}, {1, 0}, {1, 0}});
  at::Tensor u = row_weights(vec({0, 0, 0, 1}), z, vec({1, 0}), 3.0);  // unclipped: 0 0 0 4
  EXPECT_NEAR(u[3].item<float>(), 3.0, 1e-6);
}

TEST(BceLoss, WeightedMeanOfBinaryCrossEntropy) {
  std::vector<double> psi = {0.5, -0.2, 0.1}, y = {1, 0, 1}, u = {1, 2, 0.5};
  double num = 0, den = 0;
  for (int i = 0; i < 3; ++i) {
    double p = 1.0 / (1.0 + std::exp(-psi[i] / 0.25));
    num += u[i] * -(y[i] * std::log(p) + (1 - y[i]) * std::log(1 - p));
    den += u[i];
  }
  at::Tensor got = bce_loss(vec({0.5f, -0.2f, 0.1f}), vec({1, 0, 1}), vec({1, 2, 0.5f}), 0.25);
  EXPECT_NEAR(got.item<double>(), num / den, 1e-5);
}

TEST(NceLoss, SuccessRowsOnly3x3) {
  Mat zf = unit({0.1, 1.2, 2.0}), zi = unit({0.3, 1.0, 2.5});
  std::vector<double> y = {1, 0, 1}, u = {1, 1, 2};
  double num = 0, den = 0;
  for (int i = 0; i < 3; ++i) {
    if (y[i] == 0) continue;
    std::vector<double> s;
    for (int j = 0; j < 3; ++j) s.push_back(dot(zf[i], zi[j]) / 0.07);
    num += u[i] * (log_sum_exp(s) - s[i]);
    den += u[i];
  }
  at::Tensor got = nce_loss(to_tensor(zf), to_tensor(zi), vec({1, 0, 1}), vec({1, 1, 2}), 0.07);
  EXPECT_NEAR(got.item<double>(), num / den, 1e-4);
}

TEST(NceLoss, ZeroWithoutSuccess) {
  at::Tensor z = to_tensor(unit({0.1, 1.0}));
  EXPECT_EQ(nce_loss(z, z, vec({0, 0}), vec({1, 1}), 0.07).item<double>(), 0.0);
}

TEST(SymLoss, LabelSmoothedBothDirectionsPlusRegularisers) {
  Mat zi = unit({0.0, 1.1, 2.3}), zf = unit({0.4, 0.9, 3.0});
  std::vector<double> w = {1.0, 0.5, 2.0};
  AlignConfig c;
  const double eps = c.label_smoothing, tau = c.tau_sym;
  auto ce = [&](const Mat& rows, const Mat& cols) {
    double num = 0, den = 0;
    for (int i = 0; i < 3; ++i) {
      std::vector<double> s;
      for (int j = 0; j < 3; ++j) s.push_back(dot(rows[i], cols[j]) / tau);
      double lse = log_sum_exp(s), row = 0;
      for (int j = 0; j < 3; ++j) row -= (eps / 3 + (i == j ? 1 - eps : 0)) * (s[j] - lse);
      num += w[i] * row;
      den += w[i];
    }
    return num / den;
  };
  double ce_sym = 0.5 * (ce(zf, zi) + ce(zi, zf));
  double align = 0;
  for (int i = 0; i < 3; ++i) align += 2 - 2 * dot(zi[i], zf[i]);
  align /= 3;
  Mat all = zi;
  all.insert(all.end(), zf.begin(), zf.end());
  double uni = 0;
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b)
      if (a != b) uni += std::exp(-2 * (2 - 2 * dot(all[a], all[b])));
  uni = std::log(uni / 30);

  SymLoss got = sym_loss(to_tensor(zi), to_tensor(zf), vec({1.0f, 0.5f, 2.0f}), c);
  EXPECT_NEAR(got.ce.item<double>(), ce_sym, 1e-4);
  EXPECT_NEAR(got.align.item<double>(), align, 1e-5);
  EXPECT_NEAR(got.uniform.item<double>(), uni, 1e-5);
  EXPECT_NEAR(got.total.item<double>(), ce_sym + 0.02 * align + 1e-3 * uni, 1e-4);
}

TEST(SymLoss, SmoothingRaisesTheLossOfAPerfectMatch) {
  // identical pairs far apart: unsmoothed CE is ~0, smoothing keeps a floor of about eps * gap
  Mat z = unit({0.0, 2.1, 4.2});
  AlignConfig sharp, smooth;
  sharp.label_smoothing = 0.0;
  double plain = sym_loss(to_tensor(z), to_tensor(z), vec({1, 1, 1}), sharp).ce.item<double>();
  double smoothed = sym_loss(to_tensor(z), to_tensor(z), vec({1, 1, 1}), smooth).ce.item<double>();
  EXPECT_LT(plain, 1e-6);
  EXPECT_GT(smoothed, 0.5);
}

TEST(MarginLoss, HingeOnTheGap) {
  // relu(0.1 + low - high): 0.1 + 0.2 - 0.5 -> 0 ; 0.1 + 0.4 - 0.3 -> 0.2
  EXPECT_NEAR(margin_loss(vec({0.5f, 0.3f}), vec({0.2f, 0.4f}), 0.1).item<double>(), 0.1, 1e-6);
}

TEST(MarginLoss, MaskedRowsAddZeroButStillCountInTheMean) {
  // FuRL: (hinge * mask) averaged over the whole sample: rows 0.2 and 0.4 hinge, row 1 masked
  at::Tensor high = vec({0.3f, 0.0f, 0.1f}), low = vec({0.4f, 0.9f, 0.4f});
  EXPECT_NEAR(margin_loss(high, low, 0.1, vec({1, 0, 1})).item<double>(), (0.2 + 0.4) / 3, 1e-6);
}

TEST(GoalRankingLoss, OnlyPairsWithClearlyDifferentGoalDistance) {
  // pairs with d_j - d_i > 0.25: (0,1) and (0,2); (1,2) differ by 0.1 only
  // relu(0.1 - (0.3 - 0.25)) = 0.05, relu(0.1 - (0.3 - 0.5)) = 0.3; FuRL sums over the pairs and
  // divides by the batch size 3 (not by the 2 pairs that count)
  at::Tensor got = goal_ranking_loss(vec({0.3f, 0.25f, 0.5f}), vec({0.0f, 0.5f, 0.6f}), 0.1, 0.25);
  EXPECT_NEAR(got.item<double>(), (0.05 + 0.3) / 3, 1e-6);
  EXPECT_EQ(goal_ranking_loss(vec({0.3f, 0.2f}), vec({0.1f, 0.2f}), 0.1, 0.25).item<double>(), 0.0);
}

}  // namespace
}  // namespace lagea::shaping
