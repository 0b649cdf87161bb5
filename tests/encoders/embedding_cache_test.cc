#include "encoders/embedding_cache.h"

#include <gtest/gtest.h>

#include "test_images.h"

namespace lagea::encoders {
namespace {

// Wraps the hash encoder and records every batch it is asked to embed.
class RecordingTextEncoder final : public TextEncoder {
 public:
  RecordingTextEncoder() : TextEncoder("recording", 768), inner_(make_text_encoder({})) {}
  Embeddings embed(std::span<const std::string> texts) override {
    calls.emplace_back(texts.begin(), texts.end());
    return inner_->embed(texts);
  }
  std::vector<std::vector<std::string>> calls;

 private:
  std::unique_ptr<TextEncoder> inner_;
};

TEST(EmbeddingCache, EmbedsEachTextOnceInOneBatch) {
  RecordingTextEncoder encoder;
  EmbeddingCache cache(&encoder, nullptr);
  std::vector<std::string> first = {"Open a drawer.", "Reach a goal position.", "Open a drawer."};
  auto a = cache.text(first);
  ASSERT_EQ(encoder.calls.size(), 1u);
  EXPECT_EQ(encoder.calls[0],
            (std::vector<std::string>{"Open a drawer.", "Reach a goal position."}));
  EXPECT_EQ(a.rows, 3);
  EXPECT_EQ(std::vector<float>(a.row(0).begin(), a.row(0).end()),
            std::vector<float>(a.row(2).begin(), a.row(2).end()));

  std::vector<std::string> second = {"Reach a goal position.", "Push the puck."};
  auto b = cache.text(second);
  ASSERT_EQ(encoder.calls.size(), 2u);
  EXPECT_EQ(encoder.calls[1], (std::vector<std::string>{"Push the puck."}));
  EXPECT_EQ(std::vector<float>(b.row(0).begin(), b.row(0).end()),
            std::vector<float>(a.row(1).begin(), a.row(1).end()));
  EXPECT_EQ(cache.misses(), 3);
  EXPECT_EQ(cache.hits(), 2);
  EXPECT_EQ(cache.size(), 3u);

  cache.text(second);
  EXPECT_EQ(encoder.calls.size(), 2u);  // all hits: no call at all
}

TEST(EmbeddingCache, GoalImagesAreKeyedByPixelsAndSize) {
  auto encoder = make_image_encoder({.spec = "pixels"});
  EmbeddingCache cache(nullptr, encoder.get());
  auto goal = testing::scene(32, 4, 4, 8);
  auto copy = goal;  // another object, same pixels: a hit
  auto moved = goal;
  moved.rgb[0] ^= 1;  // one byte differs: a miss
  cache.image(std::span(&goal, 1));
  auto e = cache.image(std::vector<render::Image>{copy, moved});
  EXPECT_EQ(cache.hits(), 1);
  EXPECT_EQ(cache.misses(), 2);
  EXPECT_EQ(e.values.size(), 2u * encoder->dim());
  auto direct = encoder->encode(moved);
  EXPECT_EQ(std::vector<float>(e.row(1).begin(), e.row(1).end()), direct.values);
  EXPECT_NE(image_key(goal), image_key(moved));
  EXPECT_EQ(image_key(goal), image_key(copy));
  EXPECT_NE(image_key(testing::solid(2, 8, 0, 0, 0)), image_key(testing::solid(8, 2, 0, 0, 0)));
}

}  // namespace
}  // namespace lagea::encoders
