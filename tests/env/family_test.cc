// A task family added at run time (slider_family.cc: this folder's files and one registration
// call) works through every path a Meta-World task takes: name resolution, reset/step with its own
// spaces, horizon, substeps and camera, rollouts, goal images, divergence, and feedback.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "env/goal_image.h"
#include "env/rollout.h"
#include "feedback/env_record.h"
#include "feedback/reflect_episode.h"
#include "slider_family.h"

namespace lagea::env {
namespace {

class FamilyTest : public ::testing::Test {
 protected:
  void SetUp() override { test::slider_family(); }
};

TEST_F(FamilyTest, RegisteredBesideTheBuiltInFamilies) {
  const auto all = tasks::families();
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0]->name, "metaworld");
  EXPECT_EQ(all[1]->name, "fetch");
  EXPECT_EQ(all[2], &tasks::family("slider"));
  EXPECT_EQ(tasks::resolve_task_name("slider-reach").family, all[2]);
  EXPECT_EQ(tasks::resolve_task_name("reach").family, all[0]);
  try {
    tasks::make_task("slider-reach-v2");
    FAIL() << "expected lagea::Error";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("slider-reach,"), std::string::npos) << message;
    EXPECT_NE(message.find("reach-v2"), std::string::npos) << message;
  }
  // once only: a second family of that name, or one that reuses a task name, is refused
  tasks::Family again = tasks::family("slider");
  EXPECT_THROW(tasks::register_family(again), Error);
  again.name = "slider2";
  EXPECT_THROW(tasks::register_family(again), Error);
  again.default_camera = "corner2";
  EXPECT_THROW(tasks::register_family(again), Error);  // not one of its cameras
  EXPECT_EQ(tasks::families().size(), 3u);
}

TEST_F(FamilyTest, EnvironmentTakesTheFamilysSpec) {
  Environment env({.task = "slider-reach", .seed = 2});
  EXPECT_EQ(env.obs_dim(), 6);
  EXPECT_EQ(env.action_dim(), 2);
  EXPECT_EQ(env.horizon(), 150);
  EXPECT_EQ(env.substeps(), 4);
  EXPECT_EQ(env.default_camera(), "overhead");
  const Step first = env.reset(5);
  ASSERT_EQ(first.obs.size(), 6u);
  EXPECT_FLOAT_EQ(first.obs[0], -0.1f);  // the start pose the embodiment put it in
  EXPECT_FLOAT_EQ(first.obs[4], static_cast<float>(env.configuration().goal[0]));
  const double t0 = env.physics().data()->time;
  Step s = env.step(std::vector<float>{1, 0});
  EXPECT_NEAR(env.physics().data()->time - t0, 4 * env.physics().model()->opt.timestep, 1e-12);
  EXPECT_GT(s.obs[0], first.obs[0]);                              // pushed along +x
  EXPECT_THROW(env.step(std::vector<float>{0, 0, 0, 0}), Error);  // Meta-World's size
  for (int t = 2; t <= env.horizon(); ++t) s = env.step(std::vector<float>{0, 0});
  EXPECT_TRUE(s.truncated);
  EXPECT_FALSE(s.diverged);
  EXPECT_THROW(env.step(std::vector<float>{0, 0}), Error);
  // same seed, same episode; the fixed variant hides the goal
  Environment a({.task = "slider-reach", .seed = 2}), b({.task = "slider-reach", .seed = 2});
  EXPECT_EQ(a.reset(9).obs, b.reset(9).obs);
  Environment fixed({.task = "slider-reach", .variant = "fixed", .seed = 2});
  EXPECT_EQ(fixed.reset().obs[4], 0.0f);
}

TEST_F(FamilyTest, ExpertSucceedsInRollouts) {
  Environment env({.task = "slider-reach"});
  const auto expert = rollout(env, {.policy = "expert", .episodes = 3, .seed = 10});
  EXPECT_EQ(expert.final_rate(), 1.0);
  EXPECT_LT(expert.mean_first_success(), env.horizon());
  EXPECT_LT(rollout(env, {.policy = "random", .episodes = 3, .seed = 10}).final_rate(), 1.0);
}

TEST_F(FamilyTest, GoalImageIsTheFirstSuccessFrameFromTheDefaultCamera) {
  const EnvConfig config{.task = "slider-reach", .variant = "fixed", .seed = 4};
  const GoalImage goal = goal_image(config, "", 32, 32);
  Environment env(config);
  env.reset(4);
  const render::Image start = env.render("", 32, 32);
  for (int t = 1; t < goal.step; ++t) env.step(env.expert_action());
  EXPECT_TRUE(env.step(env.expert_action()).info.success);
  EXPECT_EQ(env.render("overhead", 32, 32).rgb, goal.image.rgb);
  EXPECT_NE(start.rgb, goal.image.rgb);
  EXPECT_NO_THROW(env.render("side", 16, 16));
  EXPECT_THROW(env.render("corner2", 16, 16), Error);  // Meta-World's camera is not in this scene
}

TEST_F(FamilyTest, DivergenceEndsTheEpisodeAndResetRecovers) {
  Environment env({.task = "slider-unstable"});
  env.reset(0);
  const Step s = env.step(std::vector<float>{1, 1});  // 1e13 N on a 1 kg ball
  EXPECT_TRUE(s.diverged);
  EXPECT_TRUE(s.truncated);
  EXPECT_FALSE(s.terminated);
  EXPECT_FALSE(s.info.success);
  EXPECT_EQ(s.reward, -1.0);
  try {
    env.step(std::vector<float>{0, 0});
    FAIL() << "expected lagea::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("diverged"), std::string::npos) << e.what();
  }
  Step again = env.reset(0);
  for (float v : again.obs) EXPECT_TRUE(std::isfinite(v));
  again = env.step(std::vector<float>{0, 0});
  EXPECT_FALSE(again.diverged);
  EXPECT_FALSE(again.truncated);
  // rollouts and goal images stop at the divergence instead of throwing out of the episode
  const auto summary = rollout(env, {.policy = "random", .episodes = 2});
  EXPECT_EQ(summary.final_rate(), 0.0);
  EXPECT_THROW(goal_image({.task = "slider-unstable"}, "", 16, 16), Error);  // never succeeds
}

TEST_F(FamilyTest, FeedbackReflectsOnTheFamilysEpisodes) {
  feedback::ReflectOptions o;
  o.env.task = "slider-reach";
  o.env.seed = 3;
  const feedback::Delivery d = feedback::reflect_episode(o);
  ASSERT_TRUE(d.result.ok()) << d.result.failure;
  EXPECT_EQ(d.task, "slider-reach");
  EXPECT_EQ(d.result.reflection->outcome, "success");
  // a recorder needs only the task's info: the traits come from it
  const auto task = tasks::make_task("slider-reach");
  feedback::EpisodeRecorder recorder(task->info(), 150, 4);
  EXPECT_TRUE(recorder.record().goal_for_hand);
  EXPECT_FALSE(recorder.record().needs_grasp);
  EXPECT_TRUE(recorder.wants_frame(149));
}

}  // namespace
}  // namespace lagea::env
