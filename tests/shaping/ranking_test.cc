// FuRL's positive store (method.md "What FuRL stores"), against hand-built episodes: which frames
// are positives, which of them are valid anchors, and which frame is each anchor's lag partner.
#include "shaping/ranking.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <utility>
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

// prepare() draws the next loss()'s store rows and passes them through E_i ahead of it (beside
// the reward's forward pass): over updates that step the heads, the losses, the heads they train
// and the draws are those of loss() alone. As in lagea, another use of E_i made after prepare()
// joins the loss: had prepare() built its graph, the engine would sum E_i's gradients in
// another order, and the heads would differ in their last bits.
TEST(Ranker, APreparedLossIsTheUnpreparedOne) {
  RankingConfig config;
  config.sample = 8;
  const Dims dims{.image = 2, .text = 3, .feedback = 3};
  auto train = [&](bool prepared) {
    ProjectionHeads heads(dims, HeadConfig{}, 5);
    Ranker ranker(config, true, 3);
    ranker.add_episode(numbered_frames(20), flags({}, 20));
    ranker.add_episode(numbered_frames(20), flags({12, 13}, 20));
    at::Tensor frames = numbered_frames(6), goal = torch::zeros({2});
    std::vector<double> losses;
    for (int update = 0; update < 3; ++update) {
      if (prepared) ranker.prepare(heads);
      at::Tensor z = heads.image(frames);
      at::Tensor loss = ranker.loss(heads, heads.text(torch::ones({3})), z, frames, goal) +
                        z.square().sum() * 1e-3;
      losses.push_back(loss.item<double>());
      heads.step(loss);
    }
    torch::NoGradGuard no_grad;
    return std::pair{losses, heads.image(frames)};
  };
  auto [losses, image] = train(false);
  auto [prepared_losses, prepared_image] = train(true);
  EXPECT_EQ(prepared_losses, losses);
  EXPECT_NE(losses[0], losses[2]);  // the heads did learn
  EXPECT_TRUE(torch::equal(prepared_image, image));
}

}  // namespace
}  // namespace lagea::shaping
