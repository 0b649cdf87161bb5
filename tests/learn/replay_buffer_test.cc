#include "learn/replay_buffer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "core/error.h"

namespace lagea::learn {
namespace {

const ReplayLayout kLayout{.obs_dim = 3, .action_dim = 2, .frame_dim = 4, .feedback_dim = 2};

// Transition whose every field encodes `v`, so a sampled row can be traced back.
int64_t add_tagged(ReplayBuffer& buffer, float v, int64_t episode, int step) {
  std::vector<float> obs(3, v), action(2, v + 0.5f), next(3, v + 1), frame(4, v + 2),
      next_frame(4, v + 3);
  return buffer.add({.obs = obs,
                     .action = action,
                     .reward = -v,
                     .next_obs = next,
                     .success = step % 2 == 1,
                     .episode = episode,
                     .step = step,
                     .frame_before = frame,
                     .frame_after = next_frame});
}

TEST(ReplayBuffer, SampleReturnsStoredRowsIntact) {
  ReplayBuffer buffer(kLayout, 10);
  for (int i = 0; i < 6; ++i) add_tagged(buffer, float(i), 0, i);
  Batch batch(kLayout, 32);
  Rng rng(1);
  buffer.sample(rng, batch);
  std::set<int64_t> seen;
  for (int i = 0; i < batch.size; ++i) {
    float v = batch.obs[3 * i];
    seen.insert(batch.rows[i]);
    EXPECT_EQ(batch.rows[i], static_cast<int64_t>(v));
    EXPECT_EQ(batch.action[2 * i + 1], v + 0.5f);
    EXPECT_EQ(batch.reward[i], -v);
    EXPECT_EQ(batch.next_obs[3 * i + 2], v + 1);
    EXPECT_EQ(batch.frame_before[4 * i + 3], v + 2);
    EXPECT_EQ(batch.frame_after[4 * i], v + 3);
    EXPECT_EQ(batch.step[i], v);
    EXPECT_EQ(batch.success[i], float(int(v) % 2 == 1));
    EXPECT_EQ(batch.key_weight[i], 1.0f);
    EXPECT_EQ(batch.feedback[2 * i], 0.0f);
  }
  EXPECT_EQ(seen.size(), 6u);  // 32 uniform draws over 6 rows miss one with p < 0.03
}

TEST(ReplayBuffer, GatherCopiesTheGivenRowsInOrder) {
  ReplayBuffer buffer(kLayout, 10);
  for (int i = 0; i < 6; ++i) add_tagged(buffer, float(i), i / 3, i % 3);
  Batch batch(kLayout, 3);
  std::vector<int64_t> rows = {4, 0, 4};
  buffer.gather(rows, batch);
  for (int i = 0; i < 3; ++i) {
    float v = float(rows[i]);
    EXPECT_EQ(batch.rows[i], rows[i]);
    EXPECT_EQ(batch.obs[3 * i], v);
    EXPECT_EQ(batch.frame_after[4 * i + 1], v + 3);
    EXPECT_EQ(batch.episode[i], float(rows[i] / 3));
  }
}

// Sizes the machine cannot hold are refused with the number before anything is allocated (they
// used to end in an out-of-memory abort).
TEST(ReplayBuffer, SizesBeyondTheMachinesMemoryAreRefusedUpFront) {
  ReplayLayout layout{.obs_dim = 39, .action_dim = 4, .frame_dim = 1024, .feedback_dim = 768};
  auto message = [](auto make) {
    try {
      make();
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::string replay = message([&] { ReplayBuffer(layout, int64_t{100'000'000'000}); });
  EXPECT_NE(replay.find("replay.capacity = 100000000000"), std::string::npos) << replay;
  EXPECT_NE(replay.find("GiB of memory; this machine has"), std::string::npos) << replay;
  std::string batch = message([&] { Batch(layout, 100'000'000); });
  EXPECT_NE(batch.find("sac.batch_size = 100000000"), std::string::npos) << batch;
  EXPECT_EQ(message([&] { ReplayBuffer(layout, 1000); }), "");
}

TEST(ReplayBuffer, RingOverwritesOldest) {
  ReplayBuffer buffer(kLayout, 4);
  for (int i = 0; i < 6; ++i) add_tagged(buffer, float(i), 0, i);
  EXPECT_EQ(buffer.size(), 4);
  EXPECT_EQ(buffer.obs(0)[0], 4.0f);
  EXPECT_EQ(buffer.obs(1)[0], 5.0f);
  EXPECT_EQ(buffer.obs(2)[0], 2.0f);
}

TEST(ReplayBuffer, FeedbackSkipsRowsOverwrittenByLaterEpisodes) {
  ReplayBuffer buffer(kLayout, 5);
  int64_t first = add_tagged(buffer, 0, /*episode=*/0, 0);
  for (int s = 1; s < 4; ++s) add_tagged(buffer, float(s), 0, s);
  add_tagged(buffer, 10, /*episode=*/1, 0);
  add_tagged(buffer, 11, /*episode=*/1, 1);  // wraps onto episode 0's step 0
  std::vector<float> weights{2, 3, 4, 5}, feedback{0.25f, -0.5f};
  EXPECT_EQ(buffer.write_feedback(0, first, weights, feedback), 3);
  EXPECT_EQ(buffer.episode(0), 1);
  EXPECT_EQ(buffer.key_weight(0), 1.0f);
  EXPECT_EQ(buffer.feedback(0)[0], 0.0f);
  for (int64_t row = 1; row < 4; ++row) {
    EXPECT_EQ(buffer.key_weight(row), weights[row]);
    EXPECT_EQ(buffer.feedback(row)[1], -0.5f);
  }
}

TEST(ReplayBuffer, CheckpointRoundTripAndLayoutMismatch) {
  auto path = (std::filesystem::temp_directory_path() / "lagea_replay_test.ckpt").string();
  ReplayBuffer buffer(kLayout, 8);
  for (int i = 0; i < 5; ++i) add_tagged(buffer, float(i), 0, i);
  {
    ArchiveWriter w(path);
    buffer.save(w);
    w.commit();
  }
  ArchiveReader r(path);
  ReplayBuffer copy(kLayout, 8);
  copy.restore(r);
  EXPECT_EQ(copy.size(), 5);
  Batch a(kLayout, 16), b(kLayout, 16);
  Rng ra(3), rb(3);
  buffer.sample(ra, a);
  copy.sample(rb, b);
  EXPECT_EQ(a.obs, b.obs);
  EXPECT_EQ(a.frame_after, b.frame_after);
  // resuming into a buffer of another shape must be refused, not silently misread
  ReplayBuffer other(kLayout, 9);
  EXPECT_THROW(other.restore(r), Error);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace lagea::learn
