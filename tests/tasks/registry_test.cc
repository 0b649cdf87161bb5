// The registry: Meta-World and Fetch are the built-in families, every task is reachable under all
// accepted spellings; unknown names and incomplete families are clear errors.
#include "tasks/registry.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace lagea::tasks {
namespace {

TEST(Registry, NamesAreUniqueAndUpstreamSpelled) {
  const auto names = task_names();
  ASSERT_FALSE(names.empty());
  for (size_t i = 0; i < names.size(); ++i) {
    const bool fetch = names[i].starts_with("Fetch");
    EXPECT_TRUE(names[i].ends_with(fetch ? "-v4" : "-v2")) << names[i];
    for (size_t j = 0; j < i; ++j) EXPECT_NE(names[i], names[j]);
  }
}

TEST(Registry, ResolvesEverySpelling) {
  for (const auto& name : family("metaworld").task_names()) {
    const std::string base = name.substr(0, name.size() - 3);
    EXPECT_EQ(resolve_task_name(base).task, name);
    EXPECT_EQ(resolve_task_name(base).variant, "");
    EXPECT_EQ(resolve_task_name(name).task, name);
    EXPECT_EQ(resolve_task_name(name + "-goal-hidden").variant, "fixed");
    EXPECT_EQ(resolve_task_name(name + "-goal-observable").variant, "random");
    EXPECT_EQ(make_task(name + "-goal-hidden")->info().name, name);
  }
}

TEST(Registry, ResolvesFetchSpellings) {
  for (const char* spelling : {"FetchPickAndPlace-v4", "FetchPickAndPlace", "fetch-pick-and-place",
                               "fetch_pick_and_place", "fetch-pick-place"}) {
    EXPECT_EQ(resolve_task_name(spelling).task, "FetchPickAndPlace-v4") << spelling;
  }
  EXPECT_EQ(resolve_task_name("fetch-slide").family, &family("fetch"));
  EXPECT_EQ(resolve_task_name("FetchReach-v4").variant, "");
  EXPECT_THROW(resolve_task_name("FetchReach-v1"), Error);  // upstream's older releases
  EXPECT_THROW(resolve_task_name("fetch"), Error);
}

// What the commands' --task takes: all, a family, one task in any spelling, or a list of these.
TEST(Registry, TasksNamedExpandsAllFamiliesAndSpellings) {
  EXPECT_EQ(tasks_named("all"), task_names());
  EXPECT_EQ(tasks_named("fetch"), family("fetch").task_names());
  EXPECT_EQ(tasks_named("reach"), std::vector<std::string>{"reach-v2"});
  EXPECT_EQ(tasks_named("fetch_slide"), std::vector<std::string>{"FetchSlide-v4"});
  const auto listed = tasks_named(std::vector<std::string>{"fetch-push", "metaworld"});
  ASSERT_EQ(listed.size(), 1 + family("metaworld").task_names().size());
  EXPECT_EQ(listed.front(), "FetchPush-v4");
  EXPECT_EQ(listed.back(), family("metaworld").task_names().back());
  EXPECT_THROW(tasks_named("reach-v3"), Error);
  EXPECT_TRUE(tasks_named(std::vector<std::string>{}).empty());
}

TEST(Registry, UnknownNameListsKnownTasks) {
  try {
    make_task("reach-v3");
    FAIL() << "expected lagea::Error";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("'reach-v3'"), std::string::npos) << message;
    EXPECT_NE(message.find("reach-v2"), std::string::npos) << message;
  }
  EXPECT_THROW(resolve_task_name("reach-goal-hidden"), Error);
  EXPECT_THROW(resolve_task_name(""), Error);
}

TEST(Registry, InfoIsComplete) {
  for (auto factory : family("metaworld").tasks) {
    const auto task = factory();
    const auto& info = task->info();
    EXPECT_EQ(info.family, "metaworld") << info.name;
    EXPECT_FALSE(info.instruction.empty()) << info.name;
    EXPECT_TRUE(info.scene.starts_with("metaworld/")) << info.name;
    EXPECT_TRUE(info.upstream_scene.ends_with(".xml")) << info.name;
    EXPECT_GT(info.hand_init_pos[2], 0.0) << info.name;
  }
}

TEST(Registry, MetaWorldAndFetchAreTheBuiltInFamilies) {
  const auto all = families();
  ASSERT_EQ(all.size(), 2u);
  const Family& mw = *all[0];
  EXPECT_EQ(&family("metaworld"), &mw);
  EXPECT_EQ(mw.obs_dim, 39);
  EXPECT_EQ(mw.action_dim, 4);
  EXPECT_EQ(mw.horizon, 500);
  EXPECT_EQ(mw.substeps, 5);
  EXPECT_EQ(mw.default_camera, "corner2");
  EXPECT_EQ(mw.cameras.size(), 6u);
  EXPECT_EQ(mw.dense_reward_scale, 10.0);
  EXPECT_EQ(mw.upstream_dir, "sawyer_xyz");
  EXPECT_EQ(resolve_task_name("reach").family, &mw);
  const Family& fetch = *all[1];
  EXPECT_EQ(&family("fetch"), &fetch);
  EXPECT_EQ(fetch.obs_dim, 28);  // observation 25 + desired goal 3
  EXPECT_EQ(obs_dim(fetch, make_task("fetch-reach")->info()), 13);  // 10 + 3
  EXPECT_EQ(fetch.horizon, 50);
  EXPECT_EQ(fetch.substeps, 20);
  EXPECT_NE(fetch.view(fetch.default_camera), nullptr);
  auto names = mw.task_names();
  for (const auto& n : fetch.task_names()) names.push_back(n);
  EXPECT_EQ(names, task_names());
  try {
    family("robosuite");
    FAIL() << "expected lagea::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("metaworld, fetch"), std::string::npos) << e.what();
  }
}

TEST(Registry, TraitsSayWhatTheGoalIsFor) {
  EXPECT_TRUE(make_task("reach")->info().goal_is_for_hand);
  EXPECT_FALSE(make_task("reach")->info().needs_grasp);
  EXPECT_TRUE(make_task("pick-place")->info().needs_grasp);
  EXPECT_FALSE(make_task("door-open")->info().needs_grasp);
  EXPECT_TRUE(make_task("fetch-reach")->info().goal_is_for_hand);
  EXPECT_FALSE(make_task("fetch-push")->info().needs_grasp);  // its fingers are blocked
  EXPECT_TRUE(make_task("fetch-pick-and-place")->info().needs_grasp);
}

TEST(Registry, IncompleteFamiliesAreRefused) {
  EXPECT_THROW(register_family({.name = "empty"}), Error);
  Family copy = family("metaworld");
  EXPECT_THROW(register_family(copy), Error);  // the name is taken
  copy.name = "metaworld2";
  EXPECT_THROW(register_family(copy), Error);  // its tasks say they are Meta-World's
  EXPECT_EQ(families().size(), 2u);
}

}  // namespace
}  // namespace lagea::tasks
