#include "encoders/probe.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "test_images.h"

namespace lagea::encoders {
namespace {

// Every frame gets the same vector: no information at all.
class ConstantEncoder final : public ImageEncoder {
 public:
  ConstantEncoder() : ImageEncoder("constant", 4, 64) {}

 private:
  void encode_batch(std::span<const render::Image> frames, float* out) override {
    std::fill(out, out + frames.size() * dim(), 1.0f);
  }
};

// Synthetic episodes: the expert's square slides to x = 40 and stays (success from step 6);
// the random episode's square jumps about and never gets there.
ProbeData synthetic_data() {
  ProbeData data;
  ProbeEpisode expert, random;
  for (int t = 0; t < 10; ++t) {
    const int x = std::min(40, 4 + 6 * t);
    expert.frames.push_back(testing::scene(64, x, 20, 10));
    expert.success.push_back(x == 40);
    random.frames.push_back(testing::scene(64, (t * 17) % 30, (t * 11) % 40, 10));
    random.success.push_back(false);
  }
  data.goal_steps = {6};
  data.goals = {expert.frames[6]};
  data.expert = {expert};
  data.random = {random};
  return data;
}

TEST(Probe, PixelsTrackTheSyntheticProgress) {
  auto encoder = make_image_encoder({.spec = "pixels"});
  const auto score = score_encoder(*encoder, synthetic_data());
  EXPECT_EQ(score.spec, "pixels");
  EXPECT_EQ(score.frames, 21);     // 10 + 10 frames and one goal image
  EXPECT_GT(score.spearman, 0.8);  // far-off squares are all about equally unlike the goal
  EXPECT_GT(score.auc, 0.9);
  EXPECT_GE(score.ms_per_frame, 0.0);
  // the curves it summarises: a similarity per frame, the goal frame's own being 1
  ASSERT_EQ(score.expert_similarity.size(), 1u);
  ASSERT_EQ(score.random_similarity.size(), 1u);
  EXPECT_EQ(score.expert_similarity[0].size(), 10u);
  EXPECT_EQ(score.random_similarity[0].size(), 10u);
  EXPECT_NEAR(score.expert_similarity[0][6], 1.0, 1e-6);
  EXPECT_LT(score.expert_similarity[0][0], score.expert_similarity[0][5]);
}

TEST(Probe, AnUninformativeEncoderScoresChance) {
  ConstantEncoder encoder;
  const auto score = score_encoder(encoder, synthetic_data());
  EXPECT_EQ(score.spearman, 0.0);
  EXPECT_DOUBLE_EQ(score.auc, 0.5);
}

TEST(Probe, RecordsExpertAndRandomEpisodesOfATask) {
  ProbeConfig config{.episodes = 1, .size = 16};
  config.env.task = "reach";
  const auto data = record_probe(config);
  ASSERT_EQ(data.goals.size(), 1u);
  ASSERT_EQ(data.expert.size(), 1u);
  const auto& expert = data.expert[0];
  EXPECT_EQ(expert.frames.size(), 501u);  // reset + 500 steps
  EXPECT_EQ(data.random[0].frames.size(), 501u);
  const int g = data.goal_steps[0];
  EXPECT_TRUE(expert.success[g]);
  EXPECT_FALSE(expert.success[g - 1]);
  EXPECT_EQ(data.goals[0].rgb, expert.frames[g].rgb);
  EXPECT_EQ(data.goals[0].width, 16);
}

// Each worker renders its seeds in its own environment: the same episodes, in seed order, as one.
TEST(Probe, RenderWorkersRecordTheSameEpisodes) {
  ProbeConfig config{.episodes = 3, .size = 16};
  config.env.task = "reach";
  const auto one = record_probe(config, 1);
  const auto two = record_probe(config, 2);
  ASSERT_EQ(one.goals.size(), two.goals.size());
  EXPECT_EQ(one.goal_steps, two.goal_steps);
  EXPECT_EQ(one.skipped, two.skipped);
  auto same = [](const ProbeEpisode& a, const ProbeEpisode& b) {
    ASSERT_EQ(a.frames.size(), b.frames.size());
    EXPECT_EQ(a.success, b.success);
    for (size_t t = 0; t < a.frames.size(); ++t) ASSERT_EQ(a.frames[t].rgb, b.frames[t].rgb);
  };
  for (size_t e = 0; e < one.expert.size(); ++e) {
    same(one.expert[e], two.expert[e]);
    same(one.random[e], two.random[e]);
  }
  EXPECT_EQ(record_probe(config, 8).goal_steps, one.goal_steps);  // more workers than seeds
  EXPECT_THROW(record_probe(config, 0), Error);
}

}  // namespace
}  // namespace lagea::encoders
