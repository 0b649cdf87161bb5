#include "experiments/trajectory_strip.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "sweep_fixtures.h"

namespace lagea::experiments {
namespace {

namespace fs = std::filesystem;

// The expert's successful reach episode as evenly spaced frames from the reset to the first
// success, side by side; the figure of it is a PNG.
TEST(TrajectoryStrip, IsTheExpertsEpisodeFromResetToFirstSuccess) {
  env::EnvConfig config;
  config.task = "reach";
  TaskStrip s = expert_strip(config, {.frames = 4, .size = 32});
  ASSERT_GT(s.success_step, 0);
  EXPECT_EQ(s.seed, 0u);
  ASSERT_EQ(s.steps.size(), 4u);
  EXPECT_EQ(s.steps.front(), 0);
  EXPECT_EQ(s.steps.back(), s.success_step);
  EXPECT_EQ(s.image.width, 4 * 32);
  EXPECT_EQ(s.image.height, 32);
  // the first and last frames differ: the arm moved
  std::vector<uint8_t> first, last;
  for (int y = 0; y < 32; ++y) {
    first.insert(first.end(), s.image.pixel(0, y), s.image.pixel(32, y));
    last.insert(last.end(), s.image.pixel(96, y), s.image.pixel(96, y) + 96);
  }
  EXPECT_NE(first, last);
  fs::path png = fresh_dir("lagea_trajectory_strip") / "strip.png";
  write_trajectory_figure({s, TaskStrip{"push"}}, png);  // push: no success, no row
  EXPECT_GT(fs::file_size(png), 1000u);
  EXPECT_NE(error_of([] {
              write_trajectory_figure({TaskStrip{"push"}}, "x.png");
            }).find("no task has a successful episode"),
            std::string::npos);
}

}  // namespace
}  // namespace lagea::experiments
