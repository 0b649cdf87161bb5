// Every registered task's success test on hand-placed states (our scenes): one inside the
// threshold, one just outside. A task without a case fails here, so new tasks cannot skip it.
#include <gtest/gtest.h>

#include <filesystem>

#include "success_cases.h"
#include "tasks/metaworld/common.h"
#include "tasks/registry.h"

namespace lagea::tasks {
namespace {

class SuccessTest : public ::testing::TestWithParam<std::string> {};

const testing::SuccessCase* find_case(const std::string& task) {
  for (const auto& c : testing::success_cases()) {
    if (c.task == task) return &c;
  }
  return nullptr;
}

TEST_P(SuccessTest, HandPlacedStates) {
  const auto* success_case = find_case(GetParam());
  ASSERT_NE(success_case, nullptr)
      << "add a hand-placed case for " << GetParam() << " to tests/tasks/success_cases.cc";
  auto task = make_task(GetParam());
  const auto path = std::filesystem::path(LAGEA_SCENE_DIR) / task->info().scene;
  const auto loaded = sim::load_model_file(path.string());
  std::shared_ptr<mjModel> model(mj_copyModel(nullptr, loaded.get()), sim::ModelDeleter{});
  for (bool satisfy : {true, false}) {
    sim::Physics physics(model);
    const auto robot = resolve_task_name(GetParam()).family->make_embodiment(physics, model.get());
    task->bind(physics);
    // the traits feedback reads agree with the scene: a task that needs a grasp has a body for it
    EXPECT_EQ(task->info().needs_grasp, task->grasp_body() >= 0 && !task->info().goal_is_for_hand);
    Rng rng(7);
    Configuration config = task->sample(rng);
    Scene scene{model.get(), &physics, robot.get()};
    task->place(scene, config);
    EXPECT_FALSE(task->success(scene, config)) << "the initial state already succeeds";
    success_case->pose(scene, config, satisfy);
    physics.forward();
    EXPECT_EQ(task->success(scene, config), satisfy) << (satisfy ? "satisfying" : "violating");
  }
}

INSTANTIATE_TEST_SUITE_P(AllTasks, SuccessTest, ::testing::ValuesIn(task_names()),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& ch : name)
                             if (ch == '-') ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace lagea::tasks
