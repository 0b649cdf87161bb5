// Shaped-reward equations against values computed by hand with std::tanh.
#include "shaping/reward.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>

namespace lagea::shaping {
namespace {

at::Tensor vec(std::vector<float> v) { return torch::tensor(v); }

at::Tensor planar(std::vector<double> angles) {
  at::Tensor t = torch::zeros({static_cast<int64_t>(angles.size()), 2});
  for (size_t i = 0; i < angles.size(); ++i) {
    t[i][0] = std::cos(angles[i]);
    t[i][1] = std::sin(angles[i]);
  }
  return t;
}

TEST(GoalPotential, AverageOfTwoSquashedAffinities) {
  // z at 0.3 rad, z_y at 0, z_g at pi/2: affinities cos 0.3 and sin 0.3
  at::Tensor phi = goal_potential(planar({0.3}), vec({1, 0}), vec({0, 1}), 0.05);
  double expected = 0.5 * (std::tanh((0.5 * (std::cos(0.3) + 1) - 0.5) / 0.05) +
                           std::tanh((0.5 * (std::sin(0.3) + 1) - 0.5) / 0.05));
  EXPECT_NEAR(phi[0].item<double>(), expected, 1e-5);
}

TEST(PotentialDelta, DiscountedDifferenceSquashed) {
  at::Tensor r = potential_delta(vec({0.2f}), vec({0.3f}), 0.99, 0.05);
  EXPECT_NEAR(r[0].item<double>(), std::tanh((0.99 * 0.3 - 0.2) / 0.05), 1e-5);
}

TEST(FeedbackPotential, RowwiseCosine) {
  at::Tensor psi = feedback_potential(planar({0.0, 1.0}), planar({0.5, 0.2}));
  EXPECT_NEAR(psi[0].item<double>(), std::cos(0.5), 1e-6);
  EXPECT_NEAR(psi[1].item<double>(), std::cos(0.8), 1e-6);
}

TEST(FusionAlpha, AgreementScaledThenClipped) {
  RewardConfig c;
  // agreement 1 -> 0.5 (inside); agreement 0 -> 0 -> alpha_min 0.2; cos 0.5 -> 0.375
  at::Tensor a = fusion_alpha(vec({1, 0}), planar({0.0, M_PI, M_PI / 3}), c);
  EXPECT_NEAR(a[0].item<double>(), 0.5, 1e-6);
  EXPECT_NEAR(a[1].item<double>(), 0.2, 1e-6);
  EXPECT_NEAR(a[2].item<double>(), 0.375, 1e-6);
  c.alpha_base = 2.0;
  EXPECT_NEAR(fusion_alpha(vec({1, 0}), planar({0.0}), c)[0].item<double>(), 0.95, 1e-6);
}

TEST(Fuse, MixtureClippedToUnitInterval) {
  at::Tensor r =
      fuse(vec({0.4f, 1.0f, -1.0f}), vec({-0.2f, 3.0f, -3.0f}), vec({0.25f, 0.5f, 0.5f}));
  EXPECT_NEAR(r[0].item<double>(), 0.75 * 0.4 + 0.25 * -0.2, 1e-6);
  EXPECT_EQ(r[1].item<double>(), 1.0);
  EXPECT_EQ(r[2].item<double>(), -1.0);
}

TEST(Progress, MaxOfEmaAndSquaredImprovingFraction) {
  at::Tensor r_goal = vec({1, -1, 0.5f, 0.2f});  // 3 of 4 improving -> 0.5625
  EXPECT_NEAR(progress(0.1, r_goal), 0.5625, 1e-9);
  EXPECT_NEAR(progress(0.9, r_goal), 0.9, 1e-9);
}

TEST(ShapingRho, AdaptiveFixedAndReferenceScaled) {
  RhoConfig c;
  EXPECT_NEAR(shaping_rho(0.5, c), 0.25 * (0.05 + 0.94 * 0.5), 1e-12);
  EXPECT_NEAR(shaping_rho(1.0, c), 0.25 * 0.05, 1e-12);
  c.reference_scaling = false;
  EXPECT_NEAR(shaping_rho(0.0, c), 0.99, 1e-12);
  c.adaptive = false;
  EXPECT_NEAR(shaping_rho(0.0, c), 0.5, 1e-12);
  EXPECT_NEAR(shaping_rho(0.9, c), 0.5, 1e-12);
}

TEST(FinalReward, ShapingOnFailureStepsOnly) {
  RhoConfig c;
  at::Tensor r = final_reward(vec({-1, 1, -1}), vec({0.5f, 0.5f, -1}), 0.13, c);
  EXPECT_NEAR(r[0].item<double>(), -1 + 0.13 * 0.5, 1e-6);
  EXPECT_NEAR(r[1].item<double>(), 1.0, 1e-6);
  EXPECT_NEAR(r[2].item<double>(), -1 - 0.13, 1e-6);
}

TEST(FinalReward, ReferenceClipBoundsTheTerm) {
  RhoConfig c;
  EXPECT_NEAR(final_reward(vec({-1}), vec({1}), 2.0, c)[0].item<double>(), -0.75, 1e-6);
  c.reference_scaling = false;
  EXPECT_NEAR(final_reward(vec({-1}), vec({1}), 2.0, c)[0].item<double>(), 1.0, 1e-6);
}

// One transition moving from 1.5 rad to 1.4 rad off the goal direction (both anchors at 0).
ShapedInputs toward_goal() {
  ShapedInputs in;
  in.z_before = planar({1.5});
  in.z_after = planar({1.4});
  in.z_f = planar({0.0});
  in.z_y = vec({1, 0});
  in.z_g = vec({1, 0});
  in.key_weight = vec({2.0f});
  in.has_feedback = vec({1});
  in.r_task = vec({-1});
  return in;
}

TEST(ShapedReward, FrameBeforeAndAfterTheActionGiveTheDelta) {
  RewardConfig rc;
  RhoConfig rho;
  ShapedInputs in = toward_goal();
  ShapedReward r = shaped_reward(in, 0.0, rc, rho);
  auto phi = [](double a) { return std::tanh((0.5 * (std::cos(a) + 1) - 0.5) / 0.05); };
  double r_goal = std::tanh((0.99 * phi(1.4) - phi(1.5)) / 0.05);
  double r_fb = 2.0 * std::tanh((0.99 * std::cos(1.4) - std::cos(1.5)) / 0.15);
  double alpha = 0.5;  // agreement of z_y and z_f is 1
  double r_tilde = std::clamp((1 - alpha) * r_goal + alpha * r_fb, -1.0, 1.0);
  double rho_v = 0.25 * (0.05 + 0.94 * (1 - 1.0));  // the only row improves: P = 1
  EXPECT_GT(r_goal, 0);
  EXPECT_NEAR(r.r_goal[0].item<double>(), r_goal, 1e-5);
  EXPECT_NEAR(r.r_fb[0].item<double>(), r_fb, 1e-5);
  EXPECT_NEAR(r.r_tilde[0].item<double>(), r_tilde, 1e-5);
  EXPECT_NEAR(r.rho, rho_v, 1e-9);
  EXPECT_NEAR(r.reward[0].item<double>(), -1 + rho_v * r_tilde, 1e-5);
  // the reverse transition is penalised
  std::swap(in.z_before, in.z_after);
  EXPECT_LT(shaped_reward(in, 0.0, rc, rho).r_goal[0].item<double>(), 0);
}

TEST(ShapedReward, AbsoluteAblationUsesNextFramePotentials) {
  RewardConfig rc;
  rc.absolute = true;
  ShapedReward r = shaped_reward(toward_goal(), 0.0, rc, RhoConfig{});
  EXPECT_NEAR(r.r_goal[0].item<double>(), std::tanh((0.5 * (std::cos(1.4) + 1) - 0.5) / 0.05),
              1e-5);
  EXPECT_NEAR(r.r_fb[0].item<double>(), 2.0 * std::cos(1.4), 1e-5);
}

// linear_delta: the deltas without their tanh, (gamma after - before) / 2; a discounted sum of
// them along a path telescopes to (gamma^T phi_T - phi_0) / 2, as a potential-based reward's does.
TEST(ShapedReward, LinearDeltaIsTheHalvedPotentialDifference) {
  RewardConfig rc;
  rc.linear_delta = true;
  ShapedReward r = shaped_reward(toward_goal(), 0.0, rc, RhoConfig{});
  auto phi = [](double a) { return std::tanh((0.5 * (std::cos(a) + 1) - 0.5) / 0.05); };
  EXPECT_NEAR(r.r_goal[0].item<double>(), 0.5 * (0.99 * phi(1.4) - phi(1.5)), 1e-5);
  EXPECT_NEAR(r.r_fb[0].item<double>(), 2.0 * 0.5 * (0.99 * std::cos(1.4) - std::cos(1.5)), 1e-5);
  at::Tensor path = vec({-1.0f, -0.9f, 0.6f, 1.0f, 1.0f});  // one step of 1.5: tanh would cap it
  at::Tensor deltas = potential_delta(path.slice(0, 0, 4), path.slice(0, 1, 5), 0.9, 0.05, true);
  double sum = 0, weight = 1;
  for (int t = 0; t < 4; ++t, weight *= 0.9) sum += weight * deltas[t].item<double>();
  EXPECT_NEAR(sum, 0.5 * (std::pow(0.9, 4) * 1.0 - (-1.0)), 1e-6);
}

TEST(ShapedReward, DropAblationKeepsRhoButAddsNothing) {
  RewardConfig rc;
  rc.drop = true;
  ShapedReward r = shaped_reward(toward_goal(), 0.0, rc, RhoConfig{});
  EXPECT_EQ(r.r_tilde[0].item<double>(), 0.0);
  EXPECT_EQ(r.reward[0].item<double>(), -1.0);
  EXPECT_GT(r.rho, 0.0);
}

TEST(ShapedReward, RowsWithoutFeedbackUseTheGoalTermOnly) {
  ShapedInputs in = toward_goal();
  in.has_feedback = vec({0});
  ShapedReward r = shaped_reward(in, 0.0, RewardConfig{}, RhoConfig{});
  EXPECT_EQ(r.alpha[0].item<double>(), 0.0);
  EXPECT_NEAR(r.r_tilde[0].item<double>(), r.r_goal[0].item<double>(), 1e-6);
}

// Four frames at angles 0, 0.1, 1.0, 1.2 rad; z_g at 0, z_y at pi/2, feedback on rows 0 and 1.
ShapedInputs signal_inputs() {
  ShapedInputs in;
  in.z_before = planar({0.0, 0.1, 1.0, 1.2});
  in.z_after = planar({0.1, 0.1, 1.2, 1.2});
  in.z_f = planar({0.0, 0.0, 3.0, 3.0});
  in.z_g = vec({1, 0});
  in.z_y = vec({0, 1});
  in.key_weight = torch::ones({4});
  in.has_feedback = vec({1, 1, 0, 0});
  in.r_task = vec({-1, -1, -1, 0});
  return in;
}

TEST(SignalStats, SpreadsAndSaturationOfTheShapingTerms) {
  ShapedInputs in = signal_inputs();
  RewardConfig reward;
  ShapedReward r = shaped_reward(in, 0.0, reward, RhoConfig{});
  SignalStats s = signal_stats(in, r, reward);
  std::vector<double> cos_goal = {std::cos(0.1), std::cos(0.1), std::cos(1.2), std::cos(1.2)};
  double mean = (cos_goal[0] + cos_goal[2]) / 2, half_gap = (cos_goal[0] - cos_goal[2]) / 2;
  EXPECT_NEAR(s.cos_goal_mean, mean, 1e-6);
  EXPECT_NEAR(s.cos_goal_std, half_gap, 1e-6);  // population std of two equal pairs
  EXPECT_NEAR(s.cos_instr_mean, (std::sin(0.1) + std::sin(1.2)) / 2, 1e-6);
  EXPECT_NEAR(s.psi_mean, std::cos(0.1), 1e-6);  // feedback rows only
  EXPECT_NEAR(s.psi_std, 0.0, 1e-6);
  // phi's arguments are <z, a> / (2 tau) = 10 <z, a>: saturated (|.| >= 2) where |<z, a>| >= 0.2.
  // Goal term: cos of 0, 0.1, 1.0, 1.2, 0.1, 0.1, 1.2, 1.2 -> all 8; instruction term: sin of the
  // same -> 0 and 0.1 (x3) are not (sin 0.1 = 0.0998) -> 4 of 8. 12 of 16.
  EXPECT_NEAR(s.phi_saturated, 12.0 / 16.0, 1e-9);
  // shaping = reward - r_task: nonzero only on the three failure rows
  at::Tensor shaping = r.reward - in.r_task;
  EXPECT_NEAR(s.shaping_mean, shaping.mean().item<double>(), 1e-7);
  EXPECT_EQ(shaping[3].item<float>(), 0.0f);
  EXPECT_NEAR(s.r_fb_std, r.r_fb.slice(0, 0, 2).std(false).item<double>(), 1e-7);
  EXPECT_GE(s.r_goal_saturated, 0.0);
  reward.absolute = true;
  EXPECT_TRUE(std::isnan(
      signal_stats(in, shaped_reward(in, 0.0, reward, RhoConfig{}), reward).r_goal_saturated));
  reward.absolute = false;
  reward.linear_delta = true;  // no tanh to saturate
  EXPECT_TRUE(std::isnan(
      signal_stats(in, shaped_reward(in, 0.0, reward, RhoConfig{}), reward).r_fb_saturated));
}

TEST(SignalStats, FeedbackStatisticsAreNotReportedWithoutFeedbackRows) {
  ShapedInputs in = signal_inputs();
  in.has_feedback = torch::zeros({4});
  RewardConfig reward;
  SignalStats s = signal_stats(in, shaped_reward(in, 0.0, reward, RhoConfig{}), reward);
  EXPECT_TRUE(std::isnan(s.psi_mean));
  EXPECT_TRUE(std::isnan(s.r_fb_saturated));
  EXPECT_FALSE(std::isnan(s.cos_goal_mean));
}

}  // namespace
}  // namespace lagea::shaping
