// The registry: every task is reachable under all accepted spellings; unknown names are clear
// errors that list the known tasks.
#include <gtest/gtest.h>

#include "core/error.h"
#include "tasks/registry.h"

namespace lagea::tasks {
namespace {

TEST(Registry, NamesAreUniqueAndUpstreamSpelled) {
  const auto names = task_names();
  ASSERT_FALSE(names.empty());
  for (size_t i = 0; i < names.size(); ++i) {
    EXPECT_TRUE(names[i].ends_with("-v2")) << names[i];
    for (size_t j = 0; j < i; ++j) EXPECT_NE(names[i], names[j]);
  }
}

TEST(Registry, ResolvesEverySpelling) {
  for (const auto& name : task_names()) {
    const std::string base = name.substr(0, name.size() - 3);
    EXPECT_EQ(resolve_task_name(base).task, name);
    EXPECT_EQ(resolve_task_name(base).variant, "");
    EXPECT_EQ(resolve_task_name(name).task, name);
    EXPECT_EQ(resolve_task_name(name + "-goal-hidden").variant, "fixed");
    EXPECT_EQ(resolve_task_name(name + "-goal-observable").variant, "random");
    EXPECT_EQ(make_task(name + "-goal-hidden")->info().name, name);
  }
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
  for (auto factory : registry()) {
    const auto task = factory();
    const auto& info = task->info();
    EXPECT_FALSE(info.instruction.empty()) << info.name;
    EXPECT_TRUE(info.scene.starts_with("metaworld/")) << info.name;
    EXPECT_TRUE(info.upstream_scene.ends_with(".xml")) << info.name;
    EXPECT_GT(info.hand_init_pos[2], 0.0) << info.name;
  }
}

}  // namespace
}  // namespace lagea::tasks
