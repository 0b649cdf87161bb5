// The scripted expert solves every registered task on our scenes (a few seeds, random goal),
// and goal images are the frame of its first success.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <utility>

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
  // 100 episodes, docs/tasks.md), as upstream; Fetch draws some goals within reach of the start
  // (docs/tasks.md); every other task stays unsolved.
  const bool easy = GetParam() == "reach-v2" || GetParam() == "drawer-close-v2" ||
                    GetParam() == "FetchReach-v4" || GetParam() == "FetchPush-v4";
  EXPECT_LE(summary.final_rate(), easy ? 0.5 : 0.0);
}

// Rollouts report the task's progress (Step::progress): the expert ends nearer than random
// flailing, and a Meta-World expert's last step, a success, is progress 1.
TEST_P(ExpertTest, ExpertEndsWithMoreProgressThanRandomActions) {
  Environment env({.task = GetParam(), .variant = "random"});
  const auto expert = rollout(env, {.policy = "expert", .episodes = 3, .seed = 100});
  const auto random = rollout(env, {.policy = "random", .episodes = 3, .seed = 100});
  EXPECT_GT(expert.final_progress(), random.final_progress());
  EXPECT_GT(expert.mean_progress(), 0);
  EXPECT_LE(expert.mean_progress(), expert.final_progress());
  if (env.family().name == "metaworld") EXPECT_EQ(expert.final_progress(), 1);
}

TEST_P(ExpertTest, GoalImageIsTheFirstSuccessFrame) {
  const EnvConfig config{.task = GetParam(), .variant = "fixed", .seed = 4};
  const std::string camera = tasks::resolve_task_name(GetParam()).family->default_camera;
  const auto goal = goal_image(config, camera, 32, 32);
  Environment env(config);
  env.reset(4);
  if (goal.step == 0) {  // posed: the expert never succeeds on this seed, the object is put there
    for (int t = 1; t <= env.horizon(); ++t)
      EXPECT_FALSE(env.step(env.expert_action()).info.success);
    env.reset(4);
    ASSERT_TRUE(env.pose_goal());
    EXPECT_EQ(env.render(camera, 32, 32).rgb, goal.image.rgb);
    return;
  }
  for (int t = 1; t < goal.step; ++t) EXPECT_FALSE(env.step(env.expert_action()).info.success);
  EXPECT_TRUE(env.step(env.expert_action()).info.success);
  EXPECT_EQ(env.render(camera, 32, 32).rgb, goal.image.rgb);
}

// Slide's goals reach 0.8 m beyond the puck, farther than the strongest poke the arm gives glides:
// its expert misses some of those (docs/tasks.md), so it gets a rate over more seeds.
TEST(ExpertSlide, SucceedsOnMostSeeds) {
  Environment env({.task = "FetchSlide-v4", .variant = "random"});
  const auto summary = rollout(env, {.policy = "expert", .episodes = 20, .seed = 1000});
  EXPECT_GE(summary.final_rate(), 0.8);  // 18 of 20 when measured; random: 0 of 20
}

// A block at the table's far edge with its goal back toward the robot cannot be got behind (the
// approach point, 6.5 cm behind it, lies beyond x = 1.52): Push's expert rolls it toward the robot
// over its near edge first.
TEST(ExpertPush, RollsAFarEdgeBlockTowardTheRobot) {
  Environment env({.task = "FetchPush-v4", .variant = "random"});
  const int body = mj_name2id(env.physics().model(), mjOBJ_BODY, "object0");
  int far = 0, rolled = 0, solved = 0;
  for (uint64_t seed = 1000; seed < 1030; ++seed) {
    Step step = env.reset(seed);
    const auto& [object, goal] = std::pair(step.info.object, step.info.goal);
    const double toward_robot =
        (object[0] - goal[0]) / std::hypot(object[0] - goal[0], object[1] - goal[1]);
    if (object[0] + 0.065 * toward_robot <= 1.52) continue;  // the approach point is in reach
    ++far;
    double least_upright = 1;  // the block's z axis against the world's
    for (int t = 0; t < env.horizon(); ++t) {
      step = env.step(env.expert_action());
      least_upright = std::min(least_upright, env.physics().data()->xmat[9 * body + 8]);
    }
    rolled += least_upright < 0.5;  // tipped past 60 degrees
    solved += step.info.success;
  }
  ASSERT_GE(far, 3);  // 1005, 1018, 1021, 1029 when written
  EXPECT_EQ(rolled, far);
  EXPECT_GE(solved, far - 1);  // all four when measured
}

// The Fetch robot starts every episode's clock at 0: Slide's expert times its poke by it.
TEST(ExpertSlide, EpisodeClockStartsAtZero) {
  Environment env({.task = "FetchSlide-v4", .variant = "random"});
  for (uint64_t seed : {1u, 2u}) {
    env.reset(seed);
    EXPECT_EQ(env.physics().data()->time, 0.0);
    for (int t = 0; t < 5; ++t) env.step(env.expert_action());
    EXPECT_NEAR(env.physics().data()->time,
                5 * env.substeps() * env.physics().model()->opt.timestep, 1e-9);
  }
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
