// Fetch on the upstream scenes against what the Gymnasium-Robotics v4 definitions imply: the mocap
// target of every step, an untouched block, and Slide's goals beyond the puck in x.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <filesystem>

#include "env/environment.h"
#include "tasks/registry.h"
#include "upstream_assets.h"

namespace lagea::env {
namespace {

// Upstream v4: each step the mocap is put at the gripper body and moved by 0.05 m x the action.
constexpr double kActionScale = 0.05;

Environment upstream(const std::string& task) {
  return Environment(
      {.task = task, .variant = "random", .assets = upstream_assets(tasks::family("fetch"))});
}

bool have_upstream() {
  return std::filesystem::is_directory(upstream_assets(tasks::family("fetch")));
}

// A fixed 50-step sequence: each axis in turn, both signs, at several strengths.
std::vector<float> fixed_action(int t) {
  std::vector<float> a(4, 0.0f);
  a[t % 3] = static_cast<float>((t % 2 ? -1.0 : 1.0) * (0.25 + 0.25 * (t % 4)));
  return a;
}

TEST(FetchFidelity, ReachsMocapTargetIsTheGripperPlusTheScaledActionEveryStep) {
  if (!have_upstream()) GTEST_SKIP() << "no upstream assets";
  Environment env = upstream("FetchReach-v4");
  Step s = env.reset(0);
  const mjModel* m = env.physics().model();
  const int mocap = m->body_mocapid[mj_name2id(m, mjOBJ_BODY, "robot0:mocap")];
  for (int t = 0; t < env.horizon(); ++t) {
    const std::array<double, 3> gripper = s.info.hand;
    const auto a = fixed_action(t);
    s = env.step(a);
    const double* target = env.physics().data()->mocap_pos + 3 * mocap;
    for (int i = 0; i < 3; ++i) {
      ASSERT_NEAR(target[i], gripper[i] + kActionScale * a[i], 1e-12) << "step " << t;
    }
    // the gripper follows: it moved toward the target along the action's axis
    const int axis = t % 3;
    EXPECT_GT((s.info.hand[axis] - gripper[axis]) * a[axis], 0.0) << "step " << t;
  }
}

TEST(FetchFidelity, PushsBlockStaysOnTheTableWhenUntouched) {
  if (!have_upstream()) GTEST_SKIP() << "no upstream assets";
  Environment env = upstream("FetchPush-v4");
  for (uint64_t seed : {0u, 1u, 2u}) {
    const Step start = env.reset(seed);
    Step s = start;
    // up and away from the block: the gripper never comes near it
    for (int t = 0; t < env.horizon(); ++t) s = env.step(std::vector<float>{0, 0, 0.5f, 0});
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(s.info.object[i], start.info.object[i], 1e-3) << "seed " << seed << " axis " << i;
    }
  }
}

TEST(FetchFidelity, SlidesGoalsLieBeyondThePuckInXAsTheTargetOffsetImplies) {
  if (!have_upstream()) GTEST_SKIP() << "no upstream assets";
  Environment env = upstream("FetchSlide-v4");
  // upstream: goal = start grip + U(-0.3, 0.3) per axis + (0.4, 0, 0); puck = grip + U(+-0.1)
  double sum = 0;
  const int n = 200;
  for (int seed = 0; seed < n; ++seed) {
    const Step s = env.reset(seed);
    const double ahead = s.info.goal[0] - s.info.tcp[0];
    EXPECT_GE(ahead, 0.1 - 1e-9) << "seed " << seed;
    EXPECT_LE(ahead, 0.7 + 1e-9) << "seed " << seed;
    EXPECT_GT(s.info.goal[0], s.info.object[0]) << "seed " << seed;
    sum += ahead;
  }
  EXPECT_NEAR(sum / n, 0.4, 0.03);  // U(0.1, 0.7): standard error of the mean 0.012
}

}  // namespace
}  // namespace lagea::env
