// FuRL's positive store (method.md "What FuRL stores"), against hand-built episodes: which frames
// are positives, which of them are valid anchors, and which frame is each anchor's lag partner.
#include "shaping/ranking.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <vector>

namespace lagea::shaping {
namespace {

std::vector<uint8_t> flags(const std::vector<int>& hits, int steps) {
  std::vector<uint8_t> out(steps, 0);
  for (int t : hits) out[t] = 1;
  return out;
}

// Frame t of an episode is the row (t, 100 + t): a stored row names the steps it came from.
at::Tensor numbered_frames(int steps) {
  at::Tensor t = torch::arange(steps, torch::kFloat);
  return torch::stack({t, t + 100}, 1);
}

TEST(PositivePath, UpToTheFirstSuccessThenItsConsecutiveRun) {
  // first success at 12, run 12-13, a later success at 15 is not on the path
  EXPECT_EQ(positive_path_length(flags({12, 13, 15}, 20)), 14);
  EXPECT_EQ(positive_path_length(flags({0}, 5)), 1);
  EXPECT_EQ(positive_path_length(flags({4}, 5)), 5);        // success only at the end
  EXPECT_EQ(positive_path_length(flags({2, 3, 4}, 5)), 5);  // run to the end
  EXPECT_EQ(positive_path_length(flags({}, 5)), 0);         // no success: negatives
  EXPECT_EQ(positive_path_length(std::vector<uint8_t>{}), 0);
}

TEST(PositiveRows, AnchorsFromTheLagOnPairedWithTheFrameLagStepsEarlier) {
  at::Tensor rows = positive_rows(numbered_frames(20), 14, 10);
  ASSERT_EQ(rows.sizes().vec(), (std::vector<int64_t>{14, 5}));  // (x_t, x_{t-lag}, valid)
  for (int t = 0; t < 14; ++t) {
    bool valid = t >= 10;
    int partner = valid ? t - 10 : t;
    EXPECT_EQ(rows[t][0].item<float>(), t);
    EXPECT_EQ(rows[t][1].item<float>(), 100 + t);
    EXPECT_EQ(rows[t][2].item<float>(), partner) << t;
    EXPECT_EQ(rows[t][3].item<float>(), 100 + partner) << t;
    EXPECT_EQ(rows[t][4].item<float>(), valid ? 1.0f : 0.0f) << t;
  }
  // a path shorter than the lag has no valid anchor
  EXPECT_EQ(positive_rows(numbered_frames(20), 5, 10).select(1, 4).sum().item<float>(), 0.0f);
}

TEST(Ranker, StoresThePathOfASuccessAndEveryFrameOfAFailure) {
  RankingConfig config;
  config.sample = 8;
  Ranker ranker(config, true, 3);
  ranker.add_episode(numbered_frames(20), flags({}, 20));
  EXPECT_FALSE(ranker.has_positives());
  ranker.add_episode(numbered_frames(20), flags({12, 13, 15}, 20));
  EXPECT_EQ(ranker.positives(), 14);
  ranker.add_episode(numbered_frames(30), flags({29}, 30));
  EXPECT_EQ(ranker.positives(), 14 + 30);
}

}  // namespace
}  // namespace lagea::shaping
