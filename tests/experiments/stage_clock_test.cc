#include "experiments/stage_clock.h"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

namespace lagea::experiments {
namespace {

using namespace std::chrono_literals;

size_t column(const std::string& name) {
  const auto& c = StageClock::columns();
  return static_cast<size_t>(std::find(c.begin(), c.end(), name) - c.begin());
}

TEST(StageClock, ColumnsNameEveryStageAndSideJobOnce) {
  const auto& c = StageClock::columns();
  EXPECT_EQ(c.size(), StageClock::kStages + StageClock::kSideJobs);
  EXPECT_EQ(c.front(), "time_act_ms");
  EXPECT_EQ(c[StageClock::kStages], "time_heads_ms");
  EXPECT_EQ(c.back(), "time_plain_sac_ms");
  for (const auto& name : c) EXPECT_EQ(std::count(c.begin(), c.end(), name), 1) << name;
}

// Each lap goes to its stage; physics laps count the steps the sums are divided by.
TEST(StageClock, LapsAreAttributedToTheirStagePerStep) {
  StageClock clock;
  clock.start();
  for (int step = 0; step < 2; ++step) {
    std::this_thread::sleep_for(20ms);
    clock.lap(Stage::kSac);
    clock.lap(Stage::kPhysics);  // ~0 ms
  }
  std::vector<double> ms = clock.end_episode();
  EXPECT_GE(ms[column("time_sac_ms")], 19.0);  // 40 ms over 2 steps
  EXPECT_LT(ms[column("time_sac_ms")], 200.0);
  EXPECT_LT(ms[column("time_physics_ms")], 5.0);
  EXPECT_EQ(ms[column("time_render_ms")], 0.0);
  // the next episode starts from zero; without a step its values are undefined
  std::vector<double> next = clock.end_episode();
  EXPECT_TRUE(std::isnan(next[column("time_sac_ms")]));
}

// Side threads report cumulative busy time; each episode gets the part since the last report.
TEST(StageClock, SideTotalsBecomePerEpisodeDeltas) {
  StageClock clock;
  clock.start();
  clock.lap(Stage::kPhysics);
  clock.side_total(SideJob::kHeads, 0.010);
  EXPECT_NEAR(clock.end_episode()[column("time_heads_ms")], 10.0, 1e-9);  // 10 ms / 1 step
  clock.lap(Stage::kPhysics);
  clock.lap(Stage::kPhysics);
  clock.side_total(SideJob::kHeads, 0.030);
  EXPECT_NEAR(clock.end_episode()[column("time_heads_ms")], 10.0, 1e-9);  // 20 ms / 2 steps
  // the session: 30 ms over 3 steps
  for (const auto& [name, ms] : clock.session()) {
    if (name == "heads") EXPECT_NEAR(ms, 10.0, 1e-9);
    if (name == "plain_sac") EXPECT_EQ(ms, 0.0);
  }
}

}  // namespace
}  // namespace lagea::experiments
