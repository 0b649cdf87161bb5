#include "encoders/image_encoder.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "test_images.h"

namespace lagea::encoders {
namespace {

using testing::scene;

class BuiltinImageEncoder : public ::testing::TestWithParam<const char*> {
 protected:
  std::unique_ptr<ImageEncoder> make(int batch = 64) {
    ImageEncoderConfig config;
    config.spec = GetParam();
    config.batch = batch;
    return make_image_encoder(config);
  }
  // frames of a moving object: index i has the square at x = 4 + 6 i
  std::vector<render::Image> frames(int n) {
    std::vector<render::Image> out;
    for (int i = 0; i < n; ++i) out.push_back(scene(96, 4 + 6 * i, 40, 16));
    return out;
  }
};

TEST_P(BuiltinImageEncoder, ShapeMatchesReportedDim) {
  auto encoder = make();
  EXPECT_EQ(encoder->spec(), GetParam());
  EXPECT_GT(encoder->dim(), 0);
  auto e = encoder->encode(frames(3));
  EXPECT_EQ(e.rows, 3);
  EXPECT_EQ(e.dim, encoder->dim());
  EXPECT_EQ(e.values.size(), 3u * encoder->dim());
}

TEST_P(BuiltinImageEncoder, DeterministicAcrossInstances) {
  auto a = make()->encode(frames(4));
  auto b = make()->encode(frames(4));
  EXPECT_EQ(a.values, b.values);
}

TEST_P(BuiltinImageEncoder, ChunkingAndBatchingDoNotChangeResults) {
  auto whole = make(64)->encode(frames(5));
  auto chunked = make(2)->encode(frames(5));
  auto encoder = make();
  const auto f = frames(5);
  for (int i = 0; i < 5; ++i) {
    auto alone = encoder->encode(f[i]);
    for (int k = 0; k < whole.dim; ++k) {
      EXPECT_NEAR(alone.values[k], whole.row(i)[k], 1e-5f) << "frame " << i << " value " << k;
      EXPECT_NEAR(chunked.row(i)[k], whole.row(i)[k], 1e-5f);
    }
  }
}

TEST_P(BuiltinImageEncoder, SimilarityFallsAsTheObjectMovesAway) {
  // cosine to frame 0 must fall as the square moves further from where it was
  auto e = make()->encode(frames(8));
  const double near = cosine(e.row(0), e.row(1));
  const double far = cosine(e.row(0), e.row(7));
  EXPECT_LT(far, near);
  EXPECT_LT(far, 1.0 - 1e-3);
  EXPECT_NEAR(cosine(e.row(3), e.row(3)), 1.0, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Encoders, BuiltinImageEncoder,
                         ::testing::Values("pixels", "randconv", "histogram"));

TEST(ImageEncoder, RandConvSeedChangesTheNetwork) {
  ImageEncoderConfig config{.spec = "randconv"};
  auto frame = scene(64, 10, 10, 12);
  auto a = make_image_encoder(config)->encode(frame);
  config.randconv.seed = 2;
  auto b = make_image_encoder(config)->encode(frame);
  EXPECT_NE(a.values, b.values);
}

TEST(ImageEncoder, DimensionsFollowTheConfig) {
  ImageEncoderConfig config{.spec = "pixels"};
  config.pixels.preprocess.size = 8;
  EXPECT_EQ(make_image_encoder(config)->dim(), 3 * 8 * 8);
  config.spec = "randconv";
  config.randconv.channels = 16;
  config.randconv.pool = 2;
  EXPECT_EQ(make_image_encoder(config)->dim(), 16 * 2 * 2);
  config.spec = "histogram";
  EXPECT_EQ(make_image_encoder(config)->dim(), 2 * 2 * (4 * 4 * 4 + 8));
}

TEST(ImageEncoder, PixelsCentredGivesZeroMeanRows) {
  auto e = make_image_encoder({.spec = "pixels"})->encode(scene(64, 5, 5, 20));
  double sum = 0;
  for (float v : e.values) sum += v;
  EXPECT_NEAR(sum / e.dim, 0.0, 1e-5);
}

TEST(ImageEncoder, BadSpecsAndConfigsAreErrors) {
  EXPECT_THROW(make_image_encoder({.spec = "resnet"}), Error);
  EXPECT_THROW(make_image_encoder({.spec = "torchscript:"}), Error);
  ImageEncoderConfig config{.spec = "histogram"};
  config.histogram.preprocess.normalise = "clip";
  EXPECT_THROW(make_image_encoder(config), Error);
  config = {.spec = "randconv"};
  config.randconv.layers = 0;
  EXPECT_THROW(make_image_encoder(config), Error);
  EXPECT_THROW(make_image_encoder({.spec = "pixels", .batch = 0}), Error);
}

TEST(ImageEncoder, EmptyBatchGivesNoRows) {
  auto encoder = make_image_encoder({.spec = "randconv"});
  auto e = encoder->encode(std::span<const render::Image>());
  EXPECT_EQ(e.rows, 0);
  EXPECT_EQ(e.dim, encoder->dim());
}

}  // namespace
}  // namespace lagea::encoders
