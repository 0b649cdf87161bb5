// Registry-wide environment checks: determinism (observations and frames), the fixed variant,
// the observation layout, truncation, and clear errors for bad names, paths and actions.
#include "env/environment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include "core/error.h"
#include "core/rng.h"
#include "tasks/registry.h"
#include "upstream_assets.h"

namespace lagea::env {
namespace {

class EnvTest : public ::testing::TestWithParam<std::string> {
 protected:
  EnvConfig config(const std::string& variant, int64_t seed = 3) const {
    return {.task = GetParam(), .variant = variant, .seed = seed};
  }
};

// The goal fills the observation's last three slots in every family.
size_t goal_slot(const Environment& env) { return env.obs_dim() - 3; }

std::vector<float> random_action(Rng& rng) {
  return {static_cast<float>(rng.uniform(-1, 1)), static_cast<float>(rng.uniform(-1, 1)),
          static_cast<float>(rng.uniform(-1, 1)), static_cast<float>(rng.uniform(-1, 1))};
}

// Observations of `steps` random-action steps after reset(seed), and the final frame from the
// family's default camera.
std::pair<std::vector<std::vector<float>>, render::Image> run(Environment& env, uint64_t seed,
                                                              int steps) {
  Rng actions(99);
  std::vector<std::vector<float>> obs{env.reset(seed).obs};
  for (int t = 0; t < steps; ++t) obs.push_back(env.step(random_action(actions)).obs);
  return {obs, env.render("", 48, 48)};
}

TEST_P(EnvTest, SameSeedGivesIdenticalEpisodeAndFrames) {
  Environment a(config("random")), b(config("random"));
  const auto [obs_a, frame_a] = run(a, 11, 40);
  const auto [obs_b, frame_b] = run(b, 11, 40);
  EXPECT_EQ(obs_a, obs_b);  // bit-identical floats
  EXPECT_EQ(frame_a.rgb, frame_b.rgb);
  // The same environment, reset again with the same seed, repeats itself too.
  EXPECT_EQ(run(a, 11, 40).first, obs_a);
}

TEST_P(EnvTest, DifferentSeedsDiffer) {
  Environment env(config("random"));
  const auto c1 = (env.reset(1), env.configuration());
  const auto o1 = env.reset(1).obs;
  const auto o2 = env.reset(2).obs;
  EXPECT_NE(o1, o2);
  EXPECT_FALSE(env.configuration() == c1);
}

TEST_P(EnvTest, RandomVariantResamplesAndShowsGoal) {
  Environment env(config("random"));
  const Step first = env.reset();
  const auto c1 = env.configuration();
  const Step second = env.reset();
  EXPECT_FALSE(env.configuration() == c1);
  for (size_t i = 0; i < 3; ++i) {
    const size_t slot = goal_slot(env) + i;
    EXPECT_FLOAT_EQ(second.obs[slot], static_cast<float>(env.configuration().goal[i]));
    EXPECT_FLOAT_EQ(first.obs[slot], static_cast<float>(c1.goal[i]));
  }
}

TEST_P(EnvTest, FixedVariantKeepsConfigurationAndHidesGoal) {
  Environment env(config("fixed"));
  env.reset();  // some tasks complete the goal when placing (button: the hole site)
  const auto c = env.configuration();
  for (uint64_t seed : {0u, 5u, 17u}) {
    const Step s = env.reset(seed);
    EXPECT_TRUE(env.configuration() == c);
    for (size_t i = goal_slot(env); i < s.obs.size(); ++i) EXPECT_EQ(s.obs[i], 0.0f);
    EXPECT_NE(s.info.goal, (std::array<double, 3>{0, 0, 0}));  // the goal exists, just hidden
  }
  // The run seed decides the configuration: a different run, a different one.
  Environment other(config("fixed", 4));
  other.reset();
  EXPECT_FALSE(other.configuration() == c);
  // The suffixed name selects the variant whatever --variant says (Meta-World's naming).
  if (env.family().name != "metaworld") return;
  Environment named({.task = GetParam() + "-goal-hidden", .variant = "random", .seed = 3});
  named.reset();
  EXPECT_FALSE(named.goal_observable());
  EXPECT_TRUE(named.configuration() == c);
}

TEST_P(EnvTest, ObservationLayout) {
  Environment env(config("random"));
  if (env.family().name != "metaworld") GTEST_SKIP() << "Meta-World's layout (Fetch: FetchObs)";
  Step s = env.reset(2);
  ASSERT_EQ(s.obs.size(), 39u);
  for (int i = 0; i < 18; ++i) EXPECT_EQ(s.obs[18 + i], s.obs[i]) << "slot " << i;
  Rng actions(5);
  for (int t = 0; t < 5; ++t) {
    const std::vector<float> before(s.obs.begin(), s.obs.begin() + 18);
    s = env.step(random_action(actions));
    EXPECT_EQ(std::vector<float>(s.obs.begin() + 18, s.obs.begin() + 36), before);
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_FLOAT_EQ(s.obs[i], static_cast<float>(s.info.hand[i]));
    EXPECT_FLOAT_EQ(s.obs[4 + i], static_cast<float>(s.info.object[i]));
  }
  EXPECT_GE(s.obs[3], 0.0f);
  EXPECT_LE(s.obs[3], 1.0f);
  for (int i = 11; i < 18; ++i) EXPECT_EQ(s.obs[i], 0.0f) << "slot " << i;
  double qnorm = 0;
  for (int i = 7; i < 11; ++i) qnorm += s.obs[i] * s.obs[i];
  // upstream leaves the quaternion slots zero on these tasks
  const std::string name = env.task().name;
  if (name == "drawer-close-v2" || name == "window-open-v2" || name == "window-close-v2") {
    EXPECT_EQ(qnorm, 0.0);
  } else {
    EXPECT_NEAR(qnorm, 1.0, 1e-4);
  }
}

// Fetch: upstream's `observation` then `desired_goal` (tasks/fetch/robot.cc lists the slots).
TEST(FetchObs, SlotsMatchThePrivilegedState) {
  for (const char* name : {"FetchReach-v4", "FetchPush-v4"}) {
    Environment env({.task = name, .variant = "random", .seed = 1});
    const bool reach = std::string(name) == "FetchReach-v4";
    Step s = env.reset(1);
    ASSERT_EQ(s.obs.size(), reach ? 13u : 28u) << name;
    for (int t = 0; t < 3; ++t) s = env.step(std::vector<float>{0.5f, -0.3f, 0.2f, 0});
    for (int i = 0; i < 3; ++i) {
      EXPECT_FLOAT_EQ(s.obs[i], static_cast<float>(s.info.tcp[i])) << name;
      EXPECT_FLOAT_EQ(s.obs[s.obs.size() - 3 + i], static_cast<float>(s.info.goal[i])) << name;
      if (reach) continue;
      EXPECT_FLOAT_EQ(s.obs[3 + i], static_cast<float>(s.info.object[i]));
      EXPECT_NEAR(s.obs[6 + i], s.info.object[i] - s.info.tcp[i], 1e-6);
    }
    // blocked fingers stay closed; the grip moved, so its velocity slot is not zero
    const size_t fingers = reach ? 3 : 9, grip_velocity = reach ? 5 : 20;
    EXPECT_EQ(s.obs[fingers], 0.0f);
    EXPECT_EQ(s.obs[fingers + 1], 0.0f);
    EXPECT_GT(std::abs(s.obs[grip_velocity]), 1e-3f) << name;
  }
}

TEST_P(EnvTest, TruncatesAtHorizonAndNeverTerminates) {
  Environment env(config("random"));
  env.reset(0);
  const std::vector<float> still = {0, 0, 0, -1};
  Step s;
  for (int t = 1; t <= env.horizon(); ++t) {
    s = env.step(still);
    EXPECT_FALSE(s.terminated);
    EXPECT_EQ(s.truncated, t == env.horizon());
    EXPECT_EQ(s.reward, s.info.success ? 0.0 : -1.0);
  }
  EXPECT_THROW(env.step(still), Error);
  EXPECT_FALSE(env.reset(0).truncated);
}

INSTANTIATE_TEST_SUITE_P(AllTasks, EnvTest, ::testing::ValuesIn(tasks::task_names()),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& ch : name)
                             if (ch == '-') ch = '_';
                           return name;
                         });

TEST(EnvErrors, UnknownTaskIsAClearError) {
  try {
    Environment env({.task = "open-the-pod-bay-doors"});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("open-the-pod-bay-doors"), std::string::npos);
  }
}

TEST(EnvErrors, MissingAssetsDirectoryIsAClearError) {
  try {
    Environment env({.task = "reach", .assets = "/nonexistent/metaworld"});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/metaworld"), std::string::npos);
  }
}

TEST(EnvErrors, BadActionsAreClearErrors) {
  Environment env({.task = "reach"});
  env.reset(0);
  EXPECT_THROW(env.step(std::vector<float>{0, 0, 0}), Error);
  EXPECT_THROW(env.step(std::vector<float>{0, NAN, 0, 0}), Error);
}

TEST(EnvReward, DenseReachRewardGrowsTowardTheGoal) {
  Environment env({.task = "reach", .seed = 1, .reward = "dense"});
  env.reset(1);
  double first = env.step(env.expert_action()).reward, last = first;
  for (int t = 0; t < 60; ++t) last = env.step(env.expert_action()).reward;
  EXPECT_GT(last, first);
  EXPECT_LE(last, env.family().dense_reward_scale);
}

TEST_P(EnvTest, DenseRewardIsBoundedAndOneAtSuccess) {
  Environment env({.task = GetParam(), .seed = 2, .reward = "dense"});
  env.reset(2);
  bool succeeded = false;
  for (int t = 0; t < env.horizon() && !succeeded; ++t) {
    const Step s = env.step(env.expert_action());
    EXPECT_GE(s.reward, 0.0);
    EXPECT_LE(s.reward, env.family().dense_reward_scale);
    if (s.info.success) EXPECT_EQ(s.reward, env.family().dense_reward_scale);
    succeeded = s.info.success;
  }
  EXPECT_TRUE(succeeded);
}

// The dense reward is progress, not success alone: along the expert's episode it ends higher
// before the first success than it starts, above what random actions reach from the same start.
TEST_P(EnvTest, DenseRewardRisesAlongTheExpertsEpisodeBeforeSuccess) {
  Environment env({.task = GetParam(), .seed = 2, .reward = "dense"});
  uint64_t seed = 2;
  auto episode = [&](bool expert) {
    env.reset(seed);
    Rng rng(7);
    std::vector<double> before;  // the rewards before the first success
    for (int t = 0; t < env.horizon(); ++t) {
      std::vector<float> a = env.expert_action();
      if (!expert) {
        for (auto& x : a) x = static_cast<float>(rng.uniform(-1, 1));
      }
      const Step s = env.step(a);
      if (s.info.success) break;
      before.push_back(s.reward);
    }
    return before;
  };
  std::vector<double> expert = episode(true);
  while (expert.size() < 3 && seed < 20)
    ++seed, expert = episode(true);  // FetchReach's expert may succeed at once
  ASSERT_GE(expert.size(), 3u);
  const std::vector<double> random = episode(false);
  ASSERT_FALSE(random.empty());
  EXPECT_GT(expert.back(), expert.front());
  EXPECT_GT(expert.back(), *std::max_element(random.begin(), random.end()) - 1e-9);
}

// Step::progress is what env.reward=dense pays, unscaled, also when the reward is sparse.
TEST_P(EnvTest, ProgressIsTheDenseRewardWhateverTheRewardPays) {
  Environment sparse({.task = GetParam(), .seed = 2});
  Environment dense({.task = GetParam(), .seed = 2, .reward = "dense"});
  sparse.reset(2);
  dense.reset(2);
  const double scale = dense.family().dense_reward_scale;
  for (int t = 0; t < 40; ++t) {
    const std::vector<float> a = dense.expert_action();
    const Step s = sparse.step(a), d = dense.step(a);
    ASSERT_EQ(s.progress, d.progress) << t;
    EXPECT_DOUBLE_EQ(d.reward, scale * d.progress) << t;
    EXPECT_GE(s.progress, 0) << t;
    EXPECT_LE(s.progress, 1) << t;
  }
}

TEST(EnvUpstream, LoadsAndStepsEveryTask) {
  for (const auto& name : tasks::task_names()) {
    const std::string dir = upstream_assets(*tasks::resolve_task_name(name).family);
    if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "no upstream assets at " << dir;
    Environment env({.task = name, .assets = dir});
    Step s = env.reset(0);
    if (env.family().name == "metaworld") {
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.info.hand[i], env.task().hand_init_pos[i], 0.02);
    }
    s = env.step(std::vector<float>(env.action_dim(), 0.0f));
    EXPECT_FALSE(s.diverged) << name;
    // Meta-World never starts solved; a Fetch goal may be drawn within 5 cm of the start
    if (env.family().name == "metaworld") EXPECT_FALSE(s.info.success) << name;
  }
}

// Fetch's start, upstream's initial_gripper_xpos, is the same on our scenes and upstream's.
TEST(EnvUpstream, FetchStartsWhereUpstreamDoes) {
  for (const auto& name : tasks::family("fetch").task_names()) {
    const std::string dir = upstream_assets(tasks::family("fetch"));
    if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "no upstream assets at " << dir;
    Environment ours({.task = name}), upstream({.task = name, .assets = dir});
    const Step a = ours.reset(0), b = upstream.reset(0);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(a.info.tcp[i], b.info.tcp[i], 0.005) << name;
  }
}

TEST(EnvUpstream, ExpertSucceedsOnEveryTask) {
  for (const auto& name : tasks::task_names()) {
    const std::string dir = upstream_assets(*tasks::resolve_task_name(name).family);
    if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "no upstream assets at " << dir;
    Environment env({.task = name, .assets = dir});
    env.reset(3);
    Step s;
    for (int t = 0; t < env.horizon(); ++t) s = env.step(env.expert_action());
    EXPECT_TRUE(s.info.success) << name << " on the upstream scene, seed 3, final step";
  }
}

}  // namespace
}  // namespace lagea::env
