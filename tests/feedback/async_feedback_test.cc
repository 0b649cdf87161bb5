#include "feedback/async_feedback.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "core/error.h"
#include "feedback/feedback_log.h"
#include "synthetic_episode.h"

namespace lagea::feedback {
namespace {

using Clock = std::chrono::steady_clock;

// A backend that takes `delay_s`, fails on odd episodes when asked, and records the digests.
class FakeBackend final : public Backend {
 public:
  explicit FakeBackend(double delay_s, bool fail_odd = false, bool throw_all = false)
      : delay_s_(delay_s), fail_odd_(fail_odd), throw_all_(throw_all) {}

  FeedbackResult reflect(const EpisodeRecord& record, const std::string& digest,
                         uint64_t episode) const override {
    std::this_thread::sleep_for(std::chrono::duration<double>(delay_s_));
    if (throw_all_) fail("cannot encode frame");
    {
      std::lock_guard lock(mutex_);
      digests_.push_back(digest);
    }
    FeedbackResult r;
    if (fail_odd_ && episode % 2 == 1) {
      r.failure = "no valid reflection after 10 attempt(s)";
      return r;
    }
    r.reflection = critique(record, {}, 0, episode);
    r.provenance.source = "fake";
    return r;
  }

  std::vector<std::string> digests() const {
    std::lock_guard lock(mutex_);
    return digests_;
  }

 private:
  double delay_s_;
  bool fail_odd_, throw_all_;
  mutable std::mutex mutex_;
  mutable std::vector<std::string> digests_;
};

FeedbackConfig config(int concurrency = 1, int capacity = 4, double submit_timeout_s = 0) {
  FeedbackConfig c;
  c.concurrency = concurrency;
  c.queue_capacity = capacity;
  c.submit_timeout_s = submit_timeout_s;
  return c;
}

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

TEST(AsyncFeedback, DeliversEveryEpisodeWithTheBuiltinCritic) {
  AsyncFeedback feedback(make_backend(FeedbackConfig{}, 3), config(2, 8));
  for (uint64_t e = 0; e < 6; ++e) {
    ASSERT_TRUE(feedback.submit(e, testing::pick_place({.close_gripper = e % 2 == 0})));
  }
  ASSERT_TRUE(feedback.wait_idle(10));
  auto got = feedback.poll();
  ASSERT_EQ(got.size(), 6u);
  std::vector<bool> seen(6);
  for (const auto& d : got) {
    ASSERT_TRUE(d.result.ok());
    seen[d.episode] = true;
    EXPECT_EQ(d.result.reflection->outcome, d.episode % 2 == 0 ? "success" : "failure");
  }
  EXPECT_EQ(std::count(seen.begin(), seen.end(), true), 6);
  EXPECT_TRUE(feedback.poll().empty());
  auto s = feedback.stats();
  EXPECT_EQ(s.submitted, 6);
  EXPECT_EQ(s.delivered, 6);
  EXPECT_EQ(s.failed, 0);
}

TEST(AsyncFeedback, SubmitDoesNotWaitForTheReflection) {
  auto backend = std::make_shared<FakeBackend>(0.3);
  AsyncFeedback feedback(backend, config());
  auto start = Clock::now();
  ASSERT_TRUE(feedback.submit(0, testing::pick_place()));
  EXPECT_LT(seconds_since(start), 0.1);
  EXPECT_TRUE(feedback.poll().empty());  // still being produced
  ASSERT_TRUE(feedback.wait_idle(5));
  EXPECT_GE(seconds_since(start), 0.29);
  EXPECT_EQ(feedback.poll().size(), 1u);
}

TEST(AsyncFeedback, WaitForReturnsWhenThatEpisodeIsReady) {
  auto backend = std::make_shared<FakeBackend>(0.2);
  AsyncFeedback feedback(backend, config());  // one worker: episode 1 starts after episode 0
  ASSERT_TRUE(feedback.submit(0, testing::pick_place()));
  ASSERT_TRUE(feedback.submit(1, testing::pick_place()));
  EXPECT_FALSE(feedback.wait_for(1, 0.05));  // not ready: the timeout bounds the wait
  ASSERT_TRUE(feedback.wait_for(0, 5));
  auto first = feedback.poll();  // episode 1 still has ~0.2 s to go
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].episode, 0u);
  ASSERT_TRUE(feedback.wait_for(1, 5));
  auto second = feedback.poll();
  ASSERT_EQ(second.size(), 1u);
  EXPECT_EQ(second[0].episode, 1u);
  EXPECT_FALSE(feedback.wait_for(7, 0.01));  // never submitted
}

TEST(AsyncFeedback, FullQueueDropsAfterTheTimeoutAndCounts) {
  auto backend = std::make_shared<FakeBackend>(0.4);
  AsyncFeedback feedback(backend, config(1, 1, 0.05));
  EXPECT_TRUE(feedback.submit(0, testing::pick_place()));  // taken by the worker
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_TRUE(feedback.submit(1, testing::pick_place()));  // waits in the queue
  auto start = Clock::now();
  EXPECT_FALSE(feedback.submit(2, testing::pick_place()));  // no room
  EXPECT_GE(seconds_since(start), 0.045);
  EXPECT_LT(seconds_since(start), 0.3);
  EXPECT_EQ(feedback.stats().dropped, 1);
  ASSERT_TRUE(feedback.wait_idle(5));
  EXPECT_EQ(feedback.stats().delivered, 2);
}

TEST(AsyncFeedback, FailuresAreDeliveredAndCounted) {
  auto backend = std::make_shared<FakeBackend>(0.0, /*fail_odd=*/true);
  AsyncFeedback feedback(backend, config());
  for (uint64_t e = 0; e < 4; ++e) feedback.submit(e, testing::pick_place());
  ASSERT_TRUE(feedback.wait_idle(5));
  auto got = feedback.poll();
  ASSERT_EQ(got.size(), 4u);
  for (const auto& d : got) {
    EXPECT_EQ(d.result.ok(), d.episode % 2 == 0);
    if (!d.result.ok()) EXPECT_FALSE(d.result.reflection);
  }
  EXPECT_EQ(feedback.stats().failed, 2);
}

TEST(AsyncFeedback, BackendErrorsBecomeNoFeedback) {
  AsyncFeedback feedback(std::make_shared<FakeBackend>(0.0, false, true), config());
  feedback.submit(0, testing::pick_place());
  ASSERT_TRUE(feedback.wait_idle(5));
  auto got = feedback.poll();
  ASSERT_EQ(got.size(), 1u);
  EXPECT_NE(got[0].result.failure.find("cannot encode"), std::string::npos);
  EXPECT_EQ(feedback.stats().failed, 1);
}

TEST(AsyncFeedback, PromptHistoryGrowsWithDeliveredReflections) {
  auto backend = std::make_shared<FakeBackend>(0.0);
  AsyncFeedback feedback(backend, config());
  for (uint64_t e = 0; e < 3; ++e) {
    feedback.submit(e, testing::pick_place({.close_gripper = false}));
    ASSERT_TRUE(feedback.wait_idle(5));
  }
  auto digests = backend->digests();
  ASSERT_EQ(digests.size(), 3u);
  EXPECT_EQ(digests[0], "none yet.");
  EXPECT_NE(digests[2].find("2 of the last 10: 0 success, 2 failure"), std::string::npos)
      << digests[2];
  EXPECT_NE(digests[2].find("failed_grasp x2"), std::string::npos) << digests[2];
}

TEST(AsyncFeedback, CallbackAndLogSeeEveryDelivery) {
  auto path = std::filesystem::temp_directory_path() / "lagea_async_feedback_test.jsonl";
  std::filesystem::remove(path);
  std::atomic<int> calls = 0;
  {
    FeedbackLog log(path.string());
    // a full queue waits for room (5 episodes, 4 places): on a busy machine the workers may not
    // have taken one yet, and a drop is another test's subject
    AsyncFeedback feedback(std::make_shared<FakeBackend>(0.0, true), config(2, 4, 5.0),
                           [&](const Delivery& d) {
                             ++calls;
                             log.write(d);
                           });
    for (uint64_t e = 0; e < 5; ++e) ASSERT_TRUE(feedback.submit(e, testing::pick_place()));
    ASSERT_TRUE(feedback.wait_idle(5));
  }
  EXPECT_EQ(calls, 5);
  std::ifstream in(path);
  std::string line;
  int lines = 0, ok = 0;
  while (std::getline(in, line)) {
    auto j = nlohmann::json::parse(line);
    ++lines;
    ok += j["ok"].get<bool>();
    EXPECT_TRUE(j.contains("provenance"));
    EXPECT_EQ(j["ok"].get<bool>(), j.contains("reflection"));
  }
  EXPECT_EQ(lines, 5);
  EXPECT_EQ(ok, 3);
  std::filesystem::remove(path);
}

TEST(AsyncFeedback, DestructorDoesNotWaitForQueuedEpisodes) {
  auto start = Clock::now();
  {
    AsyncFeedback feedback(std::make_shared<FakeBackend>(0.2), config(1, 8));
    for (uint64_t e = 0; e < 6; ++e) feedback.submit(e, testing::pick_place());
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_LT(seconds_since(start), 0.6);  // one in-flight call, not six
}

}  // namespace
}  // namespace lagea::feedback
