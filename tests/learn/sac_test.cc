#include "learn/sac.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "core/error.h"
#include "point_mass.h"

namespace lagea::learn {
namespace {

using testing::PointMass;

const ReplayLayout kLayout{.obs_dim = PointMass::kObsDim, .action_dim = PointMass::kActionDim};

// Small and fast: the point mass needs no 256-wide networks.
SacConfig small_config() {
  SacConfig c;
  c.hidden = 64;
  c.batch_size = 64;
  c.actor_lr = c.critic_lr = c.alpha_lr = 1e-3;
  c.gamma = 0.9;
  c.tau = 0.05;
  return c;
}

using Policy = std::function<void(std::span<const float>, std::span<float>)>;

// Mean return over `episodes` episodes from seeds 1000, 1001, ...
double mean_return(const Policy& policy, int episodes) {
  PointMass env;
  double total = 0;
  std::array<float, 2> action{};
  for (int e = 0; e < episodes; ++e) {
    auto obs = env.reset(1000 + e);
    while (!env.done()) {
      policy(obs, action);
      total += env.step(action);
      obs = env.obs();
    }
  }
  return total / episodes;
}

// Collects random warm-up steps, then one update per step, as the training loop does.
void train(Sac& sac, int steps, int warmup, uint64_t seed) {
  ReplayBuffer buffer(kLayout, steps);
  Batch batch(kLayout, sac.config().batch_size);
  Rng rng(seed);
  PointMass env;
  auto obs = env.reset(rng.next_u64());
  std::array<float, 2> action{};
  for (int t = 0; t < steps; ++t) {
    if (t < warmup) {
      for (auto& a : action) a = float(rng.uniform(-1, 1));
    } else {
      sac.act(obs, /*deterministic=*/false, action);
    }
    float reward = env.step(action);
    auto next = env.obs();
    buffer.add(
        {.obs = obs, .action = action, .reward = reward, .next_obs = next, .step = env.t() - 1});
    obs = env.done() ? env.reset(rng.next_u64()) : next;
    if (t >= warmup) {
      buffer.sample(rng, batch);
      sac.update(batch, batch.reward);
    }
  }
}

class SacLearns : public ::testing::TestWithParam<bool> {};  // bf16_gemm

TEST_P(SacLearns, PointMassWellAboveRandom) {
  set_torch_threads(1);
  SacConfig config = small_config();
  config.bf16_gemm = GetParam();
  Sac sac(config, kLayout.obs_dim, kLayout.action_dim, /*seed=*/7);
  Rng rng(99);
  double random = mean_return(
      [&rng](auto, std::span<float> a) {
        for (auto& x : a) x = float(rng.uniform(-1, 1));
      },
      20);
  train(sac, /*steps=*/3000, /*warmup=*/500, /*seed=*/7);
  double learned = mean_return([&sac](auto obs, auto a) { sac.act(obs, true, a); }, 20);
  std::printf(
      "point mass mean return over 20 episodes: random %.2f, SAC (bf16 GEMMs: %d) after 3000 "
      "steps %.2f\n",
      random, int(config.bf16_gemm), learned);
  // random wanders at mean distance ~0.5 (return ~ -10); reaching in ~5 steps gives ~ -2
  EXPECT_LT(random, -6.0);
  EXPECT_GT(learned, -3.5) << "random policy return " << random;
}

INSTANTIATE_TEST_SUITE_P(Sac, SacLearns, ::testing::Bool(),
                         [](const auto& info) { return info.param ? "Bf16Gemm" : "Float"; });

// bf16 GEMMs are an opt-in that changes the numbers (the default path is the float one the other
// tests pin), and they are deterministic for a seed too.
TEST(Sac, Bf16GemmIsOffByDefaultAndChangesTheNumbers) {
  set_torch_threads(1);
  EXPECT_FALSE(SacConfig{}.bf16_gemm);
  SacConfig bf16 = small_config();
  bf16.bf16_gemm = true;
  Sac a(small_config(), 4, 2, 1), b(bf16, 4, 2, 1), c(bf16, 4, 2, 1);
  EXPECT_EQ(a.parameters(), b.parameters());  // the same initial weights
  train(a, 300, 100, 5);
  train(b, 300, 100, 5);
  train(c, 300, 100, 5);
  EXPECT_NE(a.parameters(), b.parameters());
  EXPECT_EQ(b.parameters(), c.parameters());
}

TEST(Sac, SameSeedSameParametersOtherSeedOther) {
  set_torch_threads(1);
  Sac a(small_config(), 4, 2, 1), b(small_config(), 4, 2, 1), c(small_config(), 4, 2, 2);
  EXPECT_EQ(a.parameters(), b.parameters());
  EXPECT_NE(a.parameters(), c.parameters());
  train(a, 300, 100, 5);
  train(b, 300, 100, 5);
  EXPECT_EQ(a.parameters(), b.parameters());
}

// The twin critics on two threads compute what one thread does, bit for bit.
TEST(Sac, ParallelCriticsChangeNoNumber) {
  set_torch_threads(1);
  SacConfig serial = small_config(), parallel = small_config();
  serial.parallel_critics = false;
  parallel.parallel_critics = true;
  Sac a(serial, 4, 2, 1), b(parallel, 4, 2, 1);
  train(a, 300, 100, 5);
  train(b, 300, 100, 5);
  EXPECT_EQ(a.parameters(), b.parameters());
}

TEST(Sac, CheckpointContinuesBitIdentically) {
  set_torch_threads(1);
  auto path = (std::filesystem::temp_directory_path() / "lagea_sac_test.ckpt").string();
  Sac straight(small_config(), 4, 2, 3);
  train(straight, 200, 50, 11);
  {
    ArchiveWriter w(path);
    straight.save(w, "main.");
    w.commit();
  }
  train(straight, 200, 0, 12);

  Sac resumed(small_config(), 4, 2, /*seed=*/999);  // different init, overwritten by restore
  resumed.restore(ArchiveReader(path), "main.");
  train(resumed, 200, 0, 12);
  EXPECT_EQ(straight.parameters(), resumed.parameters());

  SacConfig wider = small_config();
  wider.hidden = 32;
  Sac mismatched(wider, 4, 2, 3);
  EXPECT_THROW(mismatched.restore(ArchiveReader(path), "main."), Error);
  std::filesystem::remove(path);
}

TEST(Sac, RefusesInvalidConfig) {
  SacConfig bad = small_config();
  bad.tau = 0;
  EXPECT_THROW(Sac(bad, 4, 2, 0), Error);
}

}  // namespace
}  // namespace lagea::learn
