#include "experiments/run_config.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/config.h"
#include "core/error.h"
#include "core/files.h"
#include "experiments/launch.h"
#include "experiments/run_dir.h"

namespace lagea::experiments {
namespace {

std::string error_of(const std::vector<std::string>& sets) {
  RunConfig c;
  try {
    configure(c, "", sets);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// The shaping methods build their task reward from the success flag, so the dense oracle would
// reach only relay's plain agent: refused, not silently ignored.
TEST(RunConfig, DenseRewardIsForSacOnly) {
  EXPECT_EQ(error_of({"train.method=sac", "env.reward=dense"}), "");
  EXPECT_NE(
      error_of({"train.method=furl", "env.reward=dense"}).find("oracle baseline of method sac"),
      std::string::npos);
}

TEST(RunConfig, AbsolutePotentialsHaveNoLinearDelta) {
  EXPECT_EQ(error_of({"train.method=lagea", "shaping.reward.linear_delta=true"}), "");
  EXPECT_NE(error_of({"shaping.reward.absolute=true", "shaping.reward.linear_delta=true"})
                .find("choose one"),
            std::string::npos);
}

TEST(RunConfig, MethodsAreTheTablesAndOldKeysPointToTheirNewNames) {
  EXPECT_NE(error_of({"train.method=dreamer"}).find("not one of sac|liv|"), std::string::npos);
  EXPECT_NE(error_of({"hook.feedback_lag=2"}).find("now 'delivery.lag'"), std::string::npos);
}

TEST(RunConfig, ConfigureIsAllOrNothing) {
  RunConfig c;
  EXPECT_THROW(configure(c, "", {"env.seed=7", "sac.tau=nan"}), Error);
  EXPECT_EQ(c.env.seed, 0);
}

TEST(RunConfig, SetOverridesEveryComponent) {
  RunConfig c;
  configure(c, "",
            {"sac.hidden=32", "replay.capacity=1000", "train.warmup=5", "env.reward=dense",
             "eval.every=7"});
  EXPECT_EQ(c.sac.hidden, 32);
  EXPECT_EQ(c.replay.capacity, 1000);
  EXPECT_EQ(c.train.warmup, 5);
  EXPECT_EQ(c.env.reward, "dense");
  EXPECT_EQ(c.eval.every, 7);
}

TEST(RunConfig, RefusesBadKeysAndValues) {
  EXPECT_NE(error_of({"sac.hiddn=32"}).find("unknown config key 'sac.hiddn'"), std::string::npos);
  EXPECT_NE(error_of({"sac.gamma=abc"}).find("sac.gamma"), std::string::npos);
  EXPECT_NE(error_of({"env.reward=shaped"}).find("sparse|dense"), std::string::npos);
  EXPECT_NE(error_of({"train.steps=0"}).find("train.steps"), std::string::npos);
  EXPECT_NE(error_of({"sac.batch_size"}).find("key=value"), std::string::npos);
  EXPECT_EQ(error_of({"sac.gamma=0.9"}), "");
}

// Every numeric key says which values it accepts, so none can reach a libtorch abort.
TEST(RunConfig, EveryNumericKeyDeclaresItsRange) {
  RunConfig c;
  for (const auto& f : config_fields(c)) {
    if (f.type == "int" || f.type == "float") EXPECT_TRUE(f.bounds.declared) << f.key;
  }
}

// A range check must not round an integer: seeds above 2^53 stay exact.
TEST(RunConfig, LargeIntegersKeepEveryDigit) {
  RunConfig c;
  configure(c, "", {"env.seed=9007199254740993"});
  EXPECT_EQ(c.env.seed, int64_t{9007199254740993});
}

TEST(RunConfig, ValuesThatUsedToAbortAreRefusedNamingTheKey) {
  for (const char* set :
       {"sac.actor_lr=-0.1", "sac.critic_lr=-0.1", "sac.alpha_lr=0", "shaping.heads.lr=-0.1",
        "shaping.heads.out=0", "feedback.num_frames=0", "shaping.key_frames.max_frames=0",
        "train.threads=1000", "train.steps=99999999999999999999", "sac.gamma=1.5",
        "shaping.reward.alpha_min=0.99"}) {
    std::string key(set, std::string_view(set).find('='));
    std::string error = error_of({set});
    EXPECT_NE(error.find("'" + key + "'"), std::string::npos) << set << ": " << error;
  }
}

// Every free-text key (model names, URLs, paths, prompts) survives config.toml, which --resume
// and `lagea eval` read back.
TEST(RunConfig, EveryStringKeyRoundTripsHostileCharacters) {
  const std::string hostile = "my\"model\\ \t'x' # [y]";
  RunConfig c;
  auto fields = config_fields(c);
  std::vector<std::string> keys;
  for (auto& f : fields) {
    if (f.type != "string" || !f.choices.empty()) continue;
    f.parse(std::string("\"") + hostile + "\"");
    keys.push_back(f.key);
  }
  ASSERT_GT(keys.size(), 5u);
  RunConfig back;
  auto back_fields = config_fields(back);
  apply_toml_text(back_fields, lagea::to_toml(fields), "config.toml");
  EXPECT_EQ(lagea::to_toml(back_fields), lagea::to_toml(fields));
  EXPECT_EQ(back.feedback.model, hostile);
  EXPECT_EQ(back.env.task, hostile);  // validate() would refuse it; the file keeps it intact
}

TEST(RunConfig, EffectiveConfigReadsBackIdentically) {
  RunConfig c;
  configure(c, "", {"sac.tau=0.125", "env.task=drawer-open"});
  std::string text = to_toml(c);
  auto path = std::filesystem::temp_directory_path() / "lagea_run_config_test.toml";
  write_file_atomic(path, text);
  RunConfig back;
  configure(back, path.string(), {});
  EXPECT_EQ(back.sac.tau, 0.125);
  EXPECT_EQ(back.env.task, "drawer-open");
  EXPECT_EQ(to_toml(back), text);
  std::filesystem::remove(path);
}

TEST(PlanTraining, FlagsWinOverSetAndResumeNeedsARun) {
  TrainArgs a;
  a.sets = {"train.steps=10", "env.seed=1"};
  a.steps = 20;
  a.run_dir = "/nonexistent/lagea-run";
  TrainOptions o = plan_training(a);
  EXPECT_EQ(o.config.train.steps, 20);
  EXPECT_EQ(o.config.env.seed, 1);
  TrainArgs r;
  r.resume = "/nonexistent/lagea-run";
  EXPECT_THROW(plan_training(r), Error);
}

// A run killed before its first checkpoint has a config and logs but nothing to continue from:
// --resume starts it over with its config instead of a dead end ("no checkpoint" / "already
// holds a run"). --run-dir beside --resume is refused, not ignored.
TEST(PlanTraining, ResumeWithoutACheckpointRestartsAndRunDirIsRefused) {
  auto dir = std::filesystem::temp_directory_path() / "lagea_plan_restart";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  RunConfig c;
  configure(c, "", {"env.seed=7", "train.steps=123"});
  write_file_atomic(RunDir{dir}.config(), to_toml(c));
  TrainArgs a;
  a.resume = dir.string();
  TrainOptions o = plan_training(a);
  EXPECT_TRUE(o.restart);
  EXPECT_FALSE(o.resume);
  EXPECT_EQ(o.config.env.seed, 7);
  EXPECT_EQ(o.run_dir, dir);
  a.run_dir = "/tmp/elsewhere";
  EXPECT_THROW(plan_training(a), Error);
  a.run_dir = dir.string();  // the same directory is fine
  EXPECT_NO_THROW(plan_training(a));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace lagea::experiments
