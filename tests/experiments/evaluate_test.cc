#include "experiments/evaluate.h"

#include <gtest/gtest.h>

namespace lagea::experiments {
namespace {

// Evaluation reports the task's progress beside success: the scripted expert ends on the goal
// (progress 1), a policy that does not move ends where it started.
TEST(Evaluate, ReportsTheTasksProgressBesideSuccess) {
  auto env = make_task_env({.task = "reach", .variant = "fixed", .seed = 4});
  const Policy expert = [&env](std::span<const float>, std::span<float> action) {
    const std::vector<float> a = env->expert_action();
    std::copy(a.begin(), a.end(), action.begin());
  };
  const Policy still = [](std::span<const float>, std::span<float> action) {
    std::fill(action.begin(), action.end(), 0.0f);
  };
  const EvalResult e = evaluate(*env, expert, 2, 11);
  const EvalResult s = evaluate(*env, still, 2, 11);
  EXPECT_EQ(e.success_final, 1);
  EXPECT_EQ(e.progress_final, 1);
  EXPECT_GT(e.progress_mean, 0);
  EXPECT_LT(e.progress_mean, 1);  // it starts away from the goal
  EXPECT_EQ(s.success_any, 0);
  EXPECT_LT(s.progress_final, 0.9);
  EXPECT_LT(s.progress_mean, e.progress_mean);
}

}  // namespace
}  // namespace lagea::experiments
