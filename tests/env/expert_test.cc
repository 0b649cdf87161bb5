// The scripted expert solves every registered task on our scenes (a few seeds, random goal),
// and goal images are the frame of its first success.
#include <gtest/gtest.h>

#include "env/goal_image.h"
#include "env/rollout.h"
#include "tasks/registry.h"

namespace lagea::env {
namespace {

class ExpertTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ExpertTest, SucceedsAtTheFinalStep) {
  Environment env({.task = GetParam(), .variant = "random"});
  const auto summary = rollout(env, {.policy = "expert", .episodes = 3, .seed = 100});
  for (size_t i = 0; i < summary.episodes.size(); ++i) {
    EXPECT_TRUE(summary.episodes[i].final_success) << "seed " << 100 + i;
  }
}

TEST_P(ExpertTest, RandomPolicyRarelySucceeds) {
  Environment env({.task = GetParam(), .variant = "random"});
  const auto summary = rollout(env, {.policy = "random", .episodes = 2, .seed = 100});
  // Random flailing sometimes ends near reach's goal or bumps the drawer shut (5 % and ~33 % over
  // 100 episodes, docs/tasks.md), as upstream; every other task stays unsolved.
  const bool easy = GetParam() == "reach-v2" || GetParam() == "drawer-close-v2";
  EXPECT_LE(summary.final_rate(), easy ? 0.5 : 0.0);
}

TEST_P(ExpertTest, GoalImageIsTheFirstSuccessFrame) {
  const EnvConfig config{.task = GetParam(), .variant = "fixed", .seed = 4};
  const auto goal = goal_image(config, "corner2", 32, 32);
  Environment env(config);
  env.reset(4);
  for (int t = 1; t < goal.step; ++t) EXPECT_FALSE(env.step(env.expert_action()).info.success);
  EXPECT_TRUE(env.step(env.expert_action()).info.success);
  EXPECT_EQ(env.render("corner2", 32, 32).rgb, goal.image.rgb);
}

INSTANTIATE_TEST_SUITE_P(AllTasks, ExpertTest, ::testing::ValuesIn(tasks::task_names()),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& ch : name)
                             if (ch == '-') ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace lagea::env
