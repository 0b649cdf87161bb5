// The fixture tiny_linear.pt (tools/make_encoder_fixture.py) maps (batch x 3 x 8 x 8) to
// (batch x 4) with weights given by a formula; here the same map is computed by hand.
#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "encoders/image_encoder.h"
#include "test_images.h"

namespace lagea::encoders {
namespace {

const std::string kFixture = std::string(LAGEA_ENCODER_TEST_DATA) + "/tiny_linear.pt";

// the formula of tools/make_encoder_fixture.py
double weight(int o, int k) { return ((o * 7 + k * 3) % 11 - 5) / 20.0; }
double bias(int o) { return 0.1 * (o + 1) - 0.25; }

ImageEncoderConfig fixture_config(int size) {
  ImageEncoderConfig config{.spec = "torchscript:" + kFixture};
  config.torchscript.preprocess = {.crop = "none", .size = size, .normalise = "clip"};
  return config;
}

// CLIP-normalised input in (channel, row, column) order, computed without preprocess().
std::vector<double> clip_input(const render::Image& image) {
  const double mean[3] = {0.48145466, 0.4578275, 0.40821073};
  const double stddev[3] = {0.26862954, 0.26130258, 0.27577711};
  std::vector<double> x;
  for (int c = 0; c < 3; ++c) {
    for (int y = 0; y < image.height; ++y) {
      for (int col = 0; col < image.width; ++col) {
        x.push_back((image.pixel(col, y)[c] / 255.0 - mean[c]) / stddev[c]);
      }
    }
  }
  return x;
}

TEST(TorchScriptImageEncoder, MatchesTheLinearMapComputedByHand) {
  auto encoder = make_image_encoder(fixture_config(8));
  ASSERT_EQ(encoder->dim(), 4);
  std::vector<render::Image> frames = {testing::scene(8, 1, 2, 3), testing::scene(8, 4, 0, 4)};
  auto e = encoder->encode(frames);
  ASSERT_EQ(e.rows, 2);
  for (int i = 0; i < 2; ++i) {
    const auto x = clip_input(frames[i]);
    ASSERT_EQ(x.size(), 192u);
    for (int o = 0; o < 4; ++o) {
      double expected = bias(o);
      for (int k = 0; k < 192; ++k) expected += weight(o, k) * x[k];
      EXPECT_NEAR(e.row(i)[o], expected, 1e-4) << "frame " << i << " output " << o;
    }
  }
}

TEST(TorchScriptImageEncoder, ResizesLargerFramesBeforeTheModule) {
  // a 32-px frame goes through the same pipeline as the 8-px reference frame of its content
  auto encoder = make_image_encoder(fixture_config(8));
  auto small = encoder->encode(testing::solid(8, 8, 200, 100, 50));
  auto large = encoder->encode(testing::solid(32, 32, 200, 100, 50));
  for (int o = 0; o < 4; ++o) EXPECT_NEAR(small.values[o], large.values[o], 1e-4);
}

TEST(TorchScriptImageEncoder, WrongInputSizeIsAClearError) {
  try {
    make_image_encoder(fixture_config(16));
    FAIL() << "a 16-px input to an 8-px module must fail";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("(1 x 3 x 16 x 16)"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("preprocess.size"), std::string::npos) << e.what();
  }
}

TEST(TorchScriptImageEncoder, MissingOrCorruptFileIsAClearError) {
  try {
    make_image_encoder({.spec = "torchscript:/nonexistent/liv.pt"});
    FAIL() << "a missing file must fail";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'/nonexistent/liv.pt': no such file"), std::string::npos)
        << e.what();
  }
  const std::string corrupt = ::testing::TempDir() + "/corrupt.pt";
  std::ofstream(corrupt) << "not a zip archive";
  try {
    make_image_encoder({.spec = "torchscript:" + corrupt});
    FAIL() << "a corrupt file must fail";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot be loaded"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lagea::encoders
