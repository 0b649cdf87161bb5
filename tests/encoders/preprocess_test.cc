#include "encoders/preprocess.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "test_images.h"

namespace lagea::encoders {
namespace {

using testing::solid;

TEST(Preprocess, SameSizeUnitIsPixelsOver255InChannelPlanes) {
  render::Image image{2, 2, {0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 255}};
  auto out = preprocess(std::span(&image, 1), {.crop = "none", .size = 2, .normalise = "unit"});
  ASSERT_EQ(out.size(), 12u);
  // plane c, pixel k -> rgb[3k + c]
  for (int c = 0; c < 3; ++c) {
    for (int k = 0; k < 4; ++k) EXPECT_FLOAT_EQ(out[c * 4 + k], image.rgb[3 * k + c] / 255.0f);
  }
}

TEST(Preprocess, ClipNormalisationOfUniformGrey) {
  auto image = solid(7, 5, 128, 128, 128);
  auto out = preprocess(std::span(&image, 1), {.crop = "centre", .size = 3, .normalise = "clip"});
  const float mean[3] = {0.48145466f, 0.4578275f, 0.40821073f};
  const float stddev[3] = {0.26862954f, 0.26130258f, 0.27577711f};
  for (int c = 0; c < 3; ++c) {
    for (int k = 0; k < 9; ++k) {
      EXPECT_NEAR(out[c * 9 + k], (128 / 255.0f - mean[c]) / stddev[c], 1e-5);
    }
  }
}

// A crop of the output's size is copied; the result is what the resampling filter gives there
// (taps {0, 1, 0}): each pixel, normalised, to the last bit.
TEST(Preprocess, ACropOfTheOutputSizeIsEachPixelNormalisedExactly) {
  render::Image image{11, 9, {}};
  for (int i = 0; i < 11 * 9 * 3; ++i) image.rgb.push_back(static_cast<uint8_t>((i * 37) % 256));
  auto out = preprocess(std::span(&image, 1), {.crop = "centre", .size = 9, .normalise = "clip"});
  const float mean[3] = {0.48145466f, 0.4578275f, 0.40821073f};
  const float stddev[3] = {0.26862954f, 0.26130258f, 0.27577711f};
  for (int c = 0; c < 3; ++c) {
    for (int y = 0; y < 9; ++y) {
      for (int x = 0; x < 9; ++x) {
        const float unit = image.pixel(x + 1, y)[c] / 255.0f;  // the crop starts at column 1
        EXPECT_EQ(out[(c * 9 + y) * 9 + x], (unit - mean[c]) / stddev[c]) << c << " " << x;
      }
    }
  }
}

TEST(Preprocess, CentreCropDropsTheSides) {
  // 8x4 frame: blue centre 4x4, red 2-pixel bands left and right
  auto image = solid(8, 4, 0, 0, 255);
  for (int y = 0; y < 4; ++y) {
    for (int x : {0, 1, 6, 7}) {
      uint8_t* p = image.rgb.data() + 3 * (y * 8 + x);
      p[0] = 255;
      p[2] = 0;
    }
  }
  auto centre =
      preprocess(std::span(&image, 1), {.crop = "centre", .size = 2, .normalise = "unit"});
  for (int k = 0; k < 4; ++k) {
    EXPECT_FLOAT_EQ(centre[k], 0.0f);      // no red
    EXPECT_FLOAT_EQ(centre[8 + k], 1.0f);  // all blue
  }
  auto whole = preprocess(std::span(&image, 1), {.crop = "none", .size = 2, .normalise = "unit"});
  EXPECT_GT(whole[0], 0.2f);  // the red band leaks in without the crop
}

TEST(Preprocess, DownscaleAveragesAllPixels) {
  // a 1-pixel checkerboard averages to mid grey (point sampling would give 0 or 1)
  render::Image image{16, 16, std::vector<uint8_t>(16 * 16 * 3)};
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) {
      const uint8_t v = (x + y) % 2 ? 255 : 0;
      for (int c = 0; c < 3; ++c) image.rgb[3 * (y * 16 + x) + c] = v;
    }
  }
  auto out = preprocess(std::span(&image, 1), {.crop = "none", .size = 4, .normalise = "unit"});
  for (float v : out) EXPECT_NEAR(v, 0.5f, 0.05f);  // border taps are one-sided
}

TEST(Preprocess, RampStaysMonotoneWhenResized) {
  render::Image image{40, 40, std::vector<uint8_t>(40 * 40 * 3)};
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 40; ++x) image.rgb[3 * (y * 40 + x)] = static_cast<uint8_t>(x * 6);
  }
  for (int size : {7, 40, 64}) {
    auto out =
        preprocess(std::span(&image, 1), {.crop = "none", .size = size, .normalise = "unit"});
    for (int y = 0; y < size; ++y) {
      for (int x = 1; x < size; ++x) EXPECT_GE(out[y * size + x], out[y * size + x - 1]);
    }
  }
}

TEST(Preprocess, BadSizeOrBufferIsAnError) {
  auto image = solid(4, 4, 1, 2, 3);
  EXPECT_THROW(preprocess(std::span(&image, 1), {.size = 0}), Error);
  image.rgb.pop_back();
  EXPECT_THROW(preprocess(std::span(&image, 1), {.size = 4}), Error);
}

}  // namespace
}  // namespace lagea::encoders
