// The built-in critic on real episodes of our Meta-World and Fetch tasks driven by the scripted
// experts, unchanged or with one deliberate fault whose diagnosis is known.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include "feedback/builtin_critic.h"
#include "feedback/env_record.h"
#include "feedback/prompt.h"
#include "feedback/taxonomy.h"
#include "tasks/registry.h"

namespace lagea::feedback {
namespace {

using Policy = std::function<std::vector<float>(env::Environment&, const env::StepInfo&)>;

EpisodeRecord run(const std::string& task, const Policy& policy, uint64_t seed = 1) {
  env::Environment environment({.task = task, .variant = "random", .seed = 0});
  env::Step step = environment.reset(seed);
  EpisodeRecorder recorder(environment, 1);
  for (int t = 0; t < environment.horizon(); ++t) {
    step = environment.step(policy(environment, step.info));
    recorder.add(step.info);
  }
  return recorder.take();
}

std::vector<float> expert(env::Environment& e, const env::StepInfo&) { return e.expert_action(); }

Reflection critic(const EpisodeRecord& r) {
  Reflection out = critique(r, {}, 0, 0);
  for (const auto& v : validate(to_json(out), limits_for(r))) ADD_FAILURE() << v.to_string();
  return out;
}

int first_success(const EpisodeRecord& r) {
  for (int t = 0; t < r.length(); ++t) {
    if (r.steps[t].success) return t;
  }
  return -1;
}

TEST(CriticOnExperts, ExpertPickPlaceIsASuccessCitingTheGraspAndTheGoal) {
  EpisodeRecord r = run("pick-place-v2", expert);
  ASSERT_TRUE(r.success);
  EXPECT_TRUE(r.needs_grasp);
  Reflection out = critic(r);
  EXPECT_EQ(out.primary_error.code, codes::kGoodGrasp);
  EXPECT_NE(std::find(out.key_frame_indices.begin(), out.key_frame_indices.end(), first_success(r)),
            out.key_frame_indices.end());
}

TEST(CriticOnExperts, ExpertWithTheGripperNeverClosingIsAFailedGrasp) {
  EpisodeRecord r = run("pick-place-v2", [](env::Environment& e, const env::StepInfo&) {
    auto a = e.expert_action();
    a[3] = -1;  // keep the gripper open
    return a;
  });
  ASSERT_FALSE(r.success);
  Reflection out = critic(r);
  EXPECT_EQ(out.primary_error.code, codes::kFailedGrasp) << out.primary_error.explanation;
  // cited frames lie where the hand first reached the object
  int reached = -1;
  for (int t = 0; t < r.length() && reached < 0; ++t) {
    const auto& s = r.steps[t];
    if (std::hypot(s.tcp[0] - s.object[0], s.tcp[1] - s.object[1], s.tcp[2] - s.object[2]) < 0.05) {
      reached = t;
    }
  }
  ASSERT_GE(reached, 0);
  EXPECT_LE(std::abs(out.key_frame_indices.front() - reached), 10)
      << out.key_frame_indices.front() << " vs " << reached;
}

TEST(CriticOnExperts, ReachSteeringBesideTheGoalIsDrift) {
  EpisodeRecord r = run("reach-v2", [](env::Environment&, const env::StepInfo& info) {
    // the expert's proportional steering, aimed 12 cm beside the goal
    std::vector<float> a(4, -1.0f);
    for (int i = 0; i < 3; ++i) {
      double target = info.goal[i] + (i == 0 ? 0.12 : 0.0);
      a[i] = static_cast<float>(std::clamp(10.0 * (target - info.tcp[i]), -1.0, 1.0));
    }
    return a;
  });
  ASSERT_FALSE(r.success);
  Reflection out = critic(r);
  EXPECT_EQ(out.primary_error.code, codes::kDriftFromGoal) << out.primary_error.explanation;
  EXPECT_EQ(out.key_frame_indices.back(), r.length() - 1);
}

// Fetch: PickAndPlace with the fingers held open (+1 opens on Fetch) never grasps.
TEST(CriticOnExperts, FetchPickAndPlaceWithOpenFingersIsAFailedGrasp) {
  EpisodeRecord r = run("FetchPickAndPlace-v4", [](env::Environment& e, const env::StepInfo&) {
    auto a = e.expert_action();
    a[3] = 1;
    return a;
  });
  ASSERT_FALSE(r.success);
  EXPECT_EQ(critic(r).primary_error.code, codes::kFailedGrasp);
}

// Fetch: Slide's expert with its pokes (at least 0.3 strong) at full strength and turned 15 degrees
// drives the puck past the goal and beside it on some seeds; the first such episode of seeds 1-20
// is drift from the goal.
TEST(CriticOnExperts, FetchSlideStruckPastTheGoalIsDrift) {
  const Policy strike = [](env::Environment& e, const env::StepInfo& info) {
    auto a = e.expert_action();
    const bool pushing =
        info.tcp[2] < info.object[2] + 0.02 &&
        std::hypot(info.tcp[0] - info.object[0], info.tcp[1] - info.object[1]) < 0.06;
    const double n = std::hypot(a[0], a[1]);
    if (pushing && n >= 0.25) {
      const double turn = std::atan2(a[1], a[0]) + 15 * std::numbers::pi / 180;
      a[0] = static_cast<float>(std::cos(turn));
      a[1] = static_cast<float>(std::sin(turn));
    }
    return a;
  };
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    EpisodeRecord r = run("FetchSlide-v4", strike, seed);
    const auto &first = r.steps.front(), &last = r.steps.back();
    const double travelled =
        std::hypot(last.object[0] - first.object[0], last.object[1] - first.object[1]);
    const double to_goal =
        std::hypot(last.goal[0] - first.object[0], last.goal[1] - first.object[1]);
    if (r.success || travelled < to_goal + 0.05) continue;  // not past the goal
    EXPECT_EQ(critic(r).primary_error.code, codes::kDriftFromGoal) << "seed " << seed;
    return;
  }
  FAIL() << "no seed of 1-20 struck the puck past the goal";
}

TEST(CriticOnExperts, ExpertReachIsASuccess) {
  EpisodeRecord r = run("reach-v2", expert);
  ASSERT_TRUE(r.success);
  EXPECT_FALSE(r.needs_grasp);
  EXPECT_EQ(critic(r).primary_error.code, codes::kGoodGrasp);
}

}  // namespace
}  // namespace lagea::feedback

namespace lagea::feedback {
namespace {

class EveryTask : public ::testing::TestWithParam<std::string> {};

// Every registered task: the expert's success gets the success code, a random policy's failure
// gets a failure code, and both reflections pass the validator.
TEST_P(EveryTask, ExpertSucceedsAndRandomFailsInTheCritic) {
  EpisodeRecord good = run(GetParam(), expert);
  ASSERT_TRUE(good.success) << "the scripted expert should solve " << GetParam();
  EXPECT_EQ(critic(good).primary_error.code, codes::kGoodGrasp);
  Rng rng(5);
  EpisodeRecord bad = run(GetParam(), [&](env::Environment&, const env::StepInfo&) {
    std::vector<float> a(4);
    for (float& x : a) x = static_cast<float>(rng.uniform(-1, 1));
    return a;
  });
  if (bad.success) GTEST_SKIP() << "random policy happened to succeed";
  Reflection out = critic(bad);
  EXPECT_FALSE(find_code(out.primary_error.code)->success);
  RecordProperty("random_diagnosis", out.primary_error.code + ": " + out.primary_error.explanation);
}

INSTANTIATE_TEST_SUITE_P(Registry, EveryTask, ::testing::ValuesIn(tasks::task_names()),
                         [](const auto& info) {
                           std::string s = info.param;
                           std::replace(s.begin(), s.end(), '-', '_');
                           return s;
                         });

}  // namespace
}  // namespace lagea::feedback
