// The progress line's rate and ETA follow the last minute, not the whole session: a fast
// warm-up must not promise a short update phase.
#include "experiments/progress.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace lagea::experiments {
namespace {

using std::chrono::milliseconds;

TEST(Progress, EtaFollowsTheRecentRateNotTheWarmUp) {
  auto now = std::chrono::steady_clock::time_point{};
  Progress p(nullptr, 100'000, 10'000, [&now] { return now; });
  // warm-up: 10,000 steps at 1,000 steps/s
  for (int64_t step = 1; step < 10'000; ++step) {
    now += milliseconds(1);
    p.update(step);
  }
  EXPECT_NEAR(p.steps_per_s(), 1000, 1);
  // its last step starts the rate over: the evaluation line there shows no ETA, not the
  // warm-up's (a 30k-step lagea run once printed "1375 steps/s ETA 0m14s" at step 10,000)
  now += milliseconds(1);
  p.eval(10'000, EvalResult{});  // the trainer evaluates at a step before its update() of it
  EXPECT_EQ(p.steps_per_s(), 0);
  EXPECT_LT(p.eta_s(), 0);
  // updates: 100 steps/s for two minutes
  for (int64_t step = 10'001; step <= 22'000; ++step) {
    now += milliseconds(10);
    p.update(step);
  }
  EXPECT_NEAR(p.steps_per_s(), 100, 2);
  EXPECT_NEAR(p.eta_s(), 78'000 / 100.0, 20);  // ~13 min left, not the ~1 min of the mean rate
}

// The evaluation lines a log file gets: no rate at the warm-up's last step is printed as "-",
// not as "0 steps/s" (which reads as a stalled run); then the update phase's rate and ETA.
TEST(Progress, EvalLinesShowNoRateAsADash) {
  std::FILE* log = std::tmpfile();
  ASSERT_NE(log, nullptr);
  auto now = std::chrono::steady_clock::time_point{};
  Progress p(log, 30'000, 10'000, [&now] { return now; });
  for (int64_t step = 1; step < 10'000; ++step) {
    now += milliseconds(1);
    p.update(step);
  }
  p.eval(10'000, EvalResult{});
  for (int64_t step = 10'001; step < 20'000; ++step) {
    now += milliseconds(10);
    p.update(step);
  }
  p.eval(20'000, EvalResult{});
  std::rewind(log);
  std::vector<std::string> lines;
  char line[256];
  while (std::fgets(line, sizeof line, log) != nullptr) lines.emplace_back(line);
  std::fclose(log);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NE(lines[0].find("  - steps/s  ETA -"), std::string::npos) << lines[0];
  EXPECT_NE(lines[1].find("  100 steps/s  ETA 1m39s"), std::string::npos) << lines[1];
}

// A slow run (a step every 4 s, as behind a hung synchronous server) shows its rate, not "0".
TEST(Progress, SlowRatesKeepTheirDigits) {
  std::FILE* log = std::tmpfile();
  ASSERT_NE(log, nullptr);
  auto now = std::chrono::steady_clock::time_point{};
  Progress p(log, 1'010, 0, [&now] { return now; });
  for (int64_t step = 1; step <= 100; ++step) {
    now += milliseconds(4'000);
    p.update(step);
  }
  p.eval(100, EvalResult{});
  std::rewind(log);
  char line[256];
  ASSERT_NE(std::fgets(line, sizeof line, log), nullptr);
  std::fclose(log);
  EXPECT_NE(std::string(line).find("  0.25 steps/s  ETA 1h00m"), std::string::npos) << line;
}

TEST(Progress, NoRateBeforeTheFirstStep) {
  Progress p(nullptr, 10);
  EXPECT_EQ(p.steps_per_s(), 0);
  EXPECT_LT(p.eta_s(), 0);
}

}  // namespace
}  // namespace lagea::experiments
