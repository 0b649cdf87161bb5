#include "shaping/key_frames.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "core/error.h"

namespace lagea::shaping {
namespace {

float mean(const std::vector<float>& x) {
  return std::accumulate(x.begin(), x.end(), 0.0f) / x.size();
}

TEST(ZScore, StandardisesWithPopulationStd) {
  auto z = zscore({1, 2, 3});
  EXPECT_NEAR(z[0], -1.2247449f, 1e-5);
  EXPECT_NEAR(z[1], 0.0f, 1e-6);
  EXPECT_NEAR(z[2], 1.2247449f, 1e-5);
}

TEST(ZScore, ConstantCurveGivesZeros) {
  for (float v : zscore({0.3f, 0.3f, 0.3f})) EXPECT_EQ(v, 0.0f);
}

TEST(Saliency, MatchesHandComputedCurve) {
  // s = 0 0 0 1 1: v = 0 0 0 1 0, |a| = 0 0 0 1 1.
  // z(s)+ = 0 0 0 1.2247 1.2247, z(|v|) = -.5 -.5 -.5 2 -.5, z(|a|) = -.8165 x3, 1.2247 x2.
  auto p = saliency({0, 0, 0, 1, 1}, KeyFrameConfig{});
  const float expected[] = {-0.313299f, -0.313299f, -0.313299f, 1.457321f, 0.707321f};
  for (int t = 0; t < 5; ++t) EXPECT_NEAR(p[t], expected[t], 1e-4) << "t=" << t;
}

TEST(SelectKeyFrames, EndpointsThenSaliencyWithSpacing) {
  // T = 20, M = 4: spacing max(1, 20 / 8) = 2.
  std::vector<float> p(20, 0.0f);
  p[10] = 5;   // taken
  p[11] = 4;   // 1 step from 10: rejected
  p[5] = 3;    // taken, fills M
  p[1] = 2.5;  // 1 step from endpoint 0: rejected
  p[15] = 2;   // would fit, but M is reached
  EXPECT_EQ(select_key_frames(p, 4), (std::vector<int>{0, 5, 10, 19}));
}

TEST(SelectKeyFrames, FullEpisodeKeepsSixteenFramesFifteenApart) {
  Rng rng(3);
  std::vector<float> p(500);
  for (auto& v : p) v = static_cast<float>(rng.uniform());
  auto keys = select_key_frames(p, 16);
  ASSERT_EQ(keys.size(), 16u);
  EXPECT_EQ(keys.front(), 0);
  EXPECT_EQ(keys.back(), 499);
  for (size_t i = 1; i < keys.size(); ++i) EXPECT_GE(keys[i] - keys[i - 1], 15);
  // the highest-saliency step is always a key frame (nothing can block it before it is chosen)
  int best = static_cast<int>(std::max_element(p.begin() + 15, p.end() - 15) - p.begin());
  EXPECT_TRUE(std::count(keys.begin(), keys.end(), best));
}

TEST(TriangularWeights, HandComputedKernelWithUnitMean) {
  // keys {0, 5}, h = 2: w~ = 1 2/3 1/3 1/3 2/3 1 2/3 1/3 0 0; w = .25 + .75 w~ sums to 6.25.
  auto w = triangular_weights(10, {0, 5}, 2, 0.25f);
  const float raw[] = {1, 0.75f, 0.5f, 0.5f, 0.75f, 1, 0.75f, 0.5f, 0.25f, 0.25f};
  for (int t = 0; t < 10; ++t) EXPECT_NEAR(w[t], raw[t] / 0.625f, 1e-5) << "t=" << t;
  EXPECT_NEAR(mean(w), 1.0f, 1e-5);
}

TEST(TriangularWeights, PaperScaleOnFullEpisode) {
  // 16 well-separated keys over 500 steps: about 0.78 away from key frames, 3.1 on one.
  auto w = triangular_weights(500, even_key_frames(500, 16), 2, 0.25f);
  EXPECT_NEAR(mean(w), 1.0f, 1e-4);
  EXPECT_NEAR(w[250], 0.78f, 0.01f);  // 250 is far from every linspace(0, 499, 16) point
  EXPECT_NEAR(w[0], 3.1f, 0.05f);
}

TEST(EvenKeyFrames, Linspace) {
  EXPECT_EQ(even_key_frames(10, 4), (std::vector<int>{0, 3, 6, 9}));
  EXPECT_EQ(even_key_frames(3, 16), (std::vector<int>{0, 1, 2}));
}

TEST(RandomKeyFrames, DistinctSortedAndSeeded) {
  Rng a(7), b(7), c(8);
  auto ka = random_key_frames(100, 16, a);
  EXPECT_EQ(ka, random_key_frames(100, 16, b));
  EXPECT_NE(ka, random_key_frames(100, 16, c));
  EXPECT_EQ(ka.size(), 16u);
  EXPECT_TRUE(std::is_sorted(ka.begin(), ka.end()));
  EXPECT_EQ(std::adjacent_find(ka.begin(), ka.end()), ka.end());
  EXPECT_GE(ka.front(), 0);
  EXPECT_LT(ka.back(), 100);
}

std::vector<float> rising_curve(int n) {
  std::vector<float> s(n);
  for (int t = 0; t < n; ++t) s[t] = t < n / 2 ? 0.1f : 0.1f + 0.02f * (t - n / 2);
  return s;
}

TEST(EpisodeKeyFrames, UniformModeGivesAllOnes) {
  KeyFrameConfig c;
  c.mode = "uniform";
  Rng rng(0);
  auto k = episode_key_frames(rising_curve(50), c, rng);
  EXPECT_TRUE(k.indices.empty());
  for (float w : k.weights) EXPECT_EQ(w, 1.0f);
}

TEST(EpisodeKeyFrames, ModesPickTheirOwnFrames) {
  auto s = rising_curve(60);
  Rng rng(1);
  KeyFrameConfig c;
  c.max_frames = 4;
  auto saliency_keys = episode_key_frames(s, c, rng).indices;
  EXPECT_EQ(saliency_keys, select_key_frames(saliency(s, c), 4));
  c.mode = "even";
  EXPECT_EQ(episode_key_frames(s, c, rng).indices, even_key_frames(60, 4));
  c.mode = "vlm";
  EXPECT_EQ(episode_key_frames(s, c, rng, {40, 3, 3, 99, -1}).indices, (std::vector<int>{3, 40}));
  EXPECT_EQ(episode_key_frames(s, c, rng, {99}).indices, saliency_keys);  // none valid: fallback
  c.mode = "random";
  auto k = episode_key_frames(s, c, rng);
  EXPECT_EQ(k.indices.size(), 4u);
  EXPECT_NEAR(mean(k.weights), 1.0f, 1e-5);
}

TEST(EpisodeKeyFrames, UnknownModeIsAnError) {
  KeyFrameConfig c;
  c.mode = "bogus";
  Rng rng(0);
  EXPECT_THROW(episode_key_frames({0, 1}, c, rng), lagea::Error);
}

}  // namespace
}  // namespace lagea::shaping
