// GIF output: a valid file with the frames written.
#include "env/video.h"

#include <gif_lib.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"

namespace lagea::env {
namespace {

TEST(Gif, WritesReadableAnimation) {
  const auto path = (std::filesystem::temp_directory_path() / "lagea_video_test.gif").string();
  {
    GifWriter gif(path, 8, 6);
    render::Image frame{8, 6, std::vector<uint8_t>(8 * 6 * 3, 0)};
    gif.add(frame);
    frame.rgb.assign(frame.rgb.size(), 255);
    gif.add(frame);
    EXPECT_THROW(gif.add(render::Image{4, 4, std::vector<uint8_t>(48)}), Error);
    gif.close();
  }
  int error = 0;
  GifFileType* gif = DGifOpenFileName(path.c_str(), &error);
  ASSERT_NE(gif, nullptr);
  ASSERT_EQ(DGifSlurp(gif), GIF_OK);
  EXPECT_EQ(gif->ImageCount, 2);
  EXPECT_EQ(gif->SWidth, 8);
  // Black then white: the first pixel's palette entries differ.
  const auto* map = gif->SColorMap;
  const auto first = map->Colors[gif->SavedImages[0].RasterBits[0]];
  const auto second = map->Colors[gif->SavedImages[1].RasterBits[0]];
  EXPECT_EQ(first.Red, 0);
  EXPECT_EQ(second.Red, 255);
  DGifCloseFile(gif, &error);
  std::filesystem::remove(path);
}

TEST(Gif, UnwritablePathIsAClearError) {
  EXPECT_THROW(GifWriter("/nonexistent/dir/x.gif", 8, 8), Error);
}

}  // namespace
}  // namespace lagea::env
