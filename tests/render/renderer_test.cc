#include "render/renderer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <thread>

#include "core/error.h"
#include "sim/physics.h"
#include "sim/scenes.h"

namespace lagea::render {
namespace {

// Number of distinct pixel values: a blank or cleared frame has one or two.
size_t distinct_colours(const Image& image) {
  std::vector<uint32_t> colours;
  for (size_t i = 0; i < image.rgb.size(); i += 3) {
    colours.push_back(image.rgb[i] << 16 | image.rgb[i + 1] << 8 | image.rgb[i + 2]);
  }
  std::sort(colours.begin(), colours.end());
  return std::unique(colours.begin(), colours.end()) - colours.begin();
}

// Renders the two-camera scene with `backend`; true when the frames are not blank, differ
// between cameras and have their rows top-down (sky above the lit floor).
bool backend_renders(const char* backend) {
  auto physics = sim::Physics::from_xml(test::kTwoCameraScene);
  Renderer renderer(physics.shared_model(), {.backend = backend});
  Image front = renderer.render(physics.data(), "front", 96, 64);
  Image top = renderer.render(physics.data(), "top", 96, 64);
  auto brightness = [&](int y) {
    int sum = 0;
    for (int x = 0; x < front.width; ++x) sum += front.pixel(x, y)[0] + front.pixel(x, y)[1];
    return sum;
  };
  return std::string(renderer.backend()) == backend && front.width == 96 && front.height == 64 &&
         front.rgb.size() == 96u * 64u * 3u && distinct_colours(front) > 10 &&
         distinct_colours(top) > 10 && front.rgb != top.rgb && brightness(0) < brightness(63);
}

TEST(RendererTest, EglBackendRendersCameras) { EXPECT_TRUE(backend_renders("egl")); }

TEST(RendererTest, OsMesaBackendRendersCameras) {
  // MuJoCo binds one OpenGL library per process, so OSMesa is checked in a fresh process.
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(std::exit(backend_renders("osmesa") ? 0 : 1), ::testing::ExitedWithCode(0), "");
}

TEST(RendererTest, SecondBackendInOneProcessIsAClearError) {
  auto physics = sim::Physics::from_xml(test::kTwoCameraScene);
  Renderer first(physics.shared_model(), {.backend = "egl"});
  EXPECT_THROW(Renderer(physics.shared_model(), {.backend = "osmesa"}), Error);
  EXPECT_THROW(Renderer(physics.shared_model(), {.backend = "vulkan"}), Error);
}

TEST(RendererTest, FreeCameraPoseChangesTheFrame) {
  auto physics = sim::Physics::from_xml(test::kTwoCameraScene);
  Renderer renderer(physics.shared_model());
  Image a, b;
  renderer.render(physics.data(), FreeCamera{{0, 0, 0.2}, 1.5, 90, -30}, 64, 64, a);
  renderer.render(physics.data(), FreeCamera{{0, 0, 0.2}, 1.5, 0, -60}, 64, 64, b);
  EXPECT_GT(distinct_colours(a), 10u);
  EXPECT_NE(a.rgb, b.rgb);
}

TEST(RendererTest, SizeChangesResizeTheBuffer) {
  auto physics = sim::Physics::from_xml(test::kTwoCameraScene);
  Renderer renderer(physics.shared_model());
  // Larger than the scene's offwidth/offheight (64): the buffer follows the request.
  Image big = renderer.render(physics.data(), "front", 200, 120);
  EXPECT_EQ(big.rgb.size(), 200u * 120u * 3u);
  EXPECT_GT(distinct_colours(big), 10u);
  EXPECT_THROW(renderer.render(physics.data(), "front", 0, 10), Error);
}

TEST(RendererTest, MissingCameraIsAClearError) {
  auto physics = sim::Physics::from_xml(test::kTwoCameraScene);
  Renderer renderer(physics.shared_model());
  try {
    renderer.render(physics.data(), "corner2", 32, 32);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no camera named 'corner2' (cameras: front, top)"),
              std::string::npos)
        << e.what();
  }
}

TEST(RendererTest, OneRendererPerThread) {
  auto physics = sim::Physics::from_xml(test::kTwoCameraScene);
  Image main_frame;
  Renderer main_renderer(physics.shared_model());
  main_renderer.render(physics.data(), "front", 48, 48, main_frame);
  std::vector<Image> frames(2);
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t) {
    threads.emplace_back([&, t] {
      auto local = physics.clone();
      Renderer renderer(local.shared_model());
      renderer.render(local.data(), "front", 48, 48, frames[t]);
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(frames[0].rgb, main_frame.rgb);
  EXPECT_EQ(frames[1].rgb, main_frame.rgb);
}

TEST(ImageTest, PngRoundTrip) {
  Image image{3, 2, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18}};
  auto path = (std::filesystem::temp_directory_path() / "lagea_png_roundtrip.png").string();
  write_png(image, path);
  Image back = read_png(path);
  std::filesystem::remove(path);
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.height, 2);
  EXPECT_EQ(back.rgb, image.rgb);
  EXPECT_THROW(write_png(image, "/nonexistent/dir/x.png"), Error);
}

}  // namespace
}  // namespace lagea::render
