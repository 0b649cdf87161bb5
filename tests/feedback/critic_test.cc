#include <gtest/gtest.h>

#include <cstdlib>

#include "feedback/builtin_critic.h"
#include "feedback/prompt.h"
#include "feedback/taxonomy.h"
#include "synthetic_episode.h"

namespace lagea::feedback {
namespace {

using testing::pick_place;

// Runs the critic and checks what every reflection must satisfy.
Reflection critic(const EpisodeRecord& r, CriticConfig c = {}, uint64_t episode = 0) {
  Reflection out = critique(r, c, 7, episode);
  auto violations = validate(to_json(out), limits_for(r));
  for (const auto& v : violations) ADD_FAILURE() << v.to_string();
  return out;
}

bool near_any(const std::vector<int>& frames, int step, int tolerance) {
  for (int f : frames) {
    if (std::abs(f - step) <= tolerance) return true;
  }
  return false;
}

TEST(BuiltinCritic, ExpertSuccessGetsTheSuccessCode) {
  auto r = pick_place();
  ASSERT_TRUE(r.success);
  Reflection out = critic(r);
  EXPECT_EQ(out.outcome, "success");
  EXPECT_EQ(out.primary_error.code, codes::kGoodGrasp);
  EXPECT_EQ(out.suggested_fix, kNoFix);
  EXPECT_TRUE(out.secondary_factors.empty());
  // cites the grasp
  EXPECT_TRUE(near_any(out.key_frame_indices, testing::kCloseStep, 2));
  EXPECT_NE(out.summary.find("pick up the puck"), std::string::npos) << out.summary;
}

TEST(BuiltinCritic, GripperNeverClosingIsAFailedGrasp) {
  auto r = pick_place({.close_gripper = false});
  ASSERT_FALSE(r.success);
  Reflection out = critic(r);
  EXPECT_EQ(out.primary_error.code, codes::kFailedGrasp) << out.primary_error.explanation;
  EXPECT_NE(out.primary_error.explanation.find("never closed"), std::string::npos);
  // the decisive moment: the hand at the object where it should have closed (steps ~50-58)
  EXPECT_TRUE(near_any(out.key_frame_indices, 56, 8))
      << ::testing::PrintToString(out.key_frame_indices);
}

TEST(BuiltinCritic, CarryingBesideTheGoalIsDrift) {
  auto r = pick_place({.target_offset = {0.10, 0.0, 0.0}});
  ASSERT_FALSE(r.success);
  Reflection out = critic(r);
  EXPECT_EQ(out.primary_error.code, codes::kDriftFromGoal) << out.primary_error.explanation;
  // decisive: where the carried object passed closest to the goal before drifting off
  int closest = 0;
  double best = 1e9;
  for (int t = 0; t < r.length(); ++t) {
    const auto& s = r.steps[t];
    double d =
        std::hypot(s.object[0] - s.goal[0], s.object[1] - s.goal[1], s.object[2] - s.goal[2]);
    if (d < best) best = d, closest = t;
  }
  ASSERT_GT(closest, 100);
  EXPECT_TRUE(near_any(out.key_frame_indices, closest, 2))
      << ::testing::PrintToString(out.key_frame_indices);
}

TEST(BuiltinCritic, StoppingShortOnCourseIsInsufficientForce) {
  // held all the way but carried only 60 % of the way along the straight line to the goal
  auto r = pick_place({.target_offset = {-0.04, -0.06, -0.072}});
  ASSERT_FALSE(r.success);
  Reflection out = critic(r);
  EXPECT_EQ(out.primary_error.code, codes::kInsufficientForce) << out.primary_error.explanation;
}

TEST(BuiltinCritic, SideApproachIsABadApproachDirection) {
  auto r = pick_place({.side_approach = true});
  Reflection out = critic(r);
  EXPECT_EQ(out.primary_error.code, codes::kBadApproach) << out.primary_error.explanation;
  EXPECT_TRUE(near_any(out.key_frame_indices, testing::kCloseStep, 2));
}

TEST(BuiltinCritic, SlipIsAFailedGraspAtTheSlip) {
  auto r = pick_place({.slip_at = 100});
  ASSERT_FALSE(r.success);
  Reflection out = critic(r);
  EXPECT_EQ(out.primary_error.code, codes::kFailedGrasp) << out.primary_error.explanation;
  EXPECT_TRUE(near_any(out.key_frame_indices, 100, 1));
}

TEST(BuiltinCritic, ReachMissIsDriftFromGoal) {
  EpisodeRecord r;
  r.task = "reach-v2";
  r.instruction = "Reach a goal position.";
  r.goal_for_hand = true;
  for (int t = 0; t < 100; ++t) {
    StepState s;
    s.goal = {0.1, 0.8, 0.2};
    double x = t < 60 ? t / 60.0 : 1.0 - (t - 60) / 80.0;  // approaches, then wanders back
    s.tcp = {0.1 * x, 0.4 + 0.35 * x, 0.2};
    s.object = {0.3, 0.6, 0.02};
    s.finger_opening = 1;
    r.steps.push_back(s);
  }
  Reflection out = critic(r);
  EXPECT_EQ(out.primary_error.code, codes::kDriftFromGoal);
  EXPECT_TRUE(near_any(out.key_frame_indices, 60, 1));
}

TEST(BuiltinCritic, DeterministicForASeed) {
  auto r = pick_place({.close_gripper = false});
  CriticConfig noisy{.noise = 0.5};
  int differ = 0;
  for (uint64_t e = 0; e < 20; ++e) {
    EXPECT_EQ(to_json(critique(r, noisy, 3, e)), to_json(critique(r, noisy, 3, e)));
    differ += to_json(critique(r, noisy, 3, e)) != to_json(critique(r, noisy, 4, e));
  }
  EXPECT_GT(differ, 0);  // another seed draws other noise
}

TEST(BuiltinCritic, NoiseChangesCodesAtTheRequestedRate) {
  auto r = pick_place({.close_gripper = false});
  CriticConfig noisy{.noise = 0.3};
  int wrong = 0;
  const int n = 400;
  for (int e = 0; e < n; ++e) {
    Reflection out = critic(r, noisy, e);
    if (out.primary_error.code != codes::kFailedGrasp) ++wrong;
  }
  EXPECT_NEAR(static_cast<double>(wrong) / n, 0.3, 0.07);
  // noise never turns a success into a failure code
  auto s = pick_place();
  for (int e = 0; e < 50; ++e)
    EXPECT_EQ(critic(s, {.noise = 1.0}, e).primary_error.code, codes::kGoodGrasp);
}

TEST(FrameSteps, UniformWithEndpoints) {
  EXPECT_EQ(frame_steps(500, 64).size(), 64u);
  EXPECT_EQ(frame_steps(500, 64).front(), 0);
  EXPECT_EQ(frame_steps(500, 64).back(), 499);
  EXPECT_EQ(frame_steps(500, 64)[1], 8);  // round(499 / 63)
  EXPECT_EQ(frame_steps(10, 64).size(), 10u);
  EXPECT_EQ(frame_steps(10, 1), std::vector<int>{9});
  EXPECT_TRUE(frame_steps(0, 4).empty());
}

}  // namespace
}  // namespace lagea::feedback
