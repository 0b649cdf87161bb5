// Feedback off the critical path: episode i's reflection is produced on worker threads while
// episode i+1 is collected. A bounded queue holds waiting episodes; results come back through
// poll() (never blocks) or a callback. Nothing waits forever: a full queue drops the episode
// after submit_timeout_s, a failed reflection is delivered as "no feedback", and both are counted.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "feedback/backend.h"
#include "feedback/history.h"

namespace lagea::feedback {

struct Delivery {
  uint64_t episode = 0;
  std::string task;
  std::string instruction;
  FeedbackResult result;
};

struct FeedbackStats {
  int64_t submitted = 0;  // accepted into the queue
  int64_t delivered = 0;  // results handed out, failures included
  int64_t failed = 0;     // delivered without feedback
  int64_t dropped = 0;    // refused because the queue stayed full
};

class AsyncFeedback {
 public:
  // Called on a worker thread for each delivery, before it is available to poll().
  using Callback = std::function<void(const Delivery&)>;

  AsyncFeedback(std::shared_ptr<const Backend> backend, const FeedbackConfig& config,
                Callback on_delivery = {});
  // Discards queued episodes (counted as dropped), abandons in-flight calls (Backend::cancel: they
  // are delivered as failed) and joins the workers.
  ~AsyncFeedback();
  AsyncFeedback(const AsyncFeedback&) = delete;
  AsyncFeedback& operator=(const AsyncFeedback&) = delete;

  // Queues an episode; false if the queue stayed full for submit_timeout_s (episode dropped).
  bool submit(uint64_t episode, EpisodeRecord record);
  // Deliveries completed since the last call, in completion order.
  std::vector<Delivery> poll();
  // Waits until every accepted episode was delivered, at most timeout_s; true when idle.
  bool wait_idle(double timeout_s);
  // Waits until the delivery of `episode` is ready for poll(), at most timeout_s; true if so.
  bool wait_for(uint64_t episode, double timeout_s);
  FeedbackStats stats() const;

 private:
  struct Job {
    uint64_t episode;
    EpisodeRecord record;
  };
  void work(int nice);
  Delivery run(Job& job) const;

  std::shared_ptr<const Backend> backend_;
  int capacity_;
  double submit_timeout_s_;
  Callback on_delivery_;
  History history_;

  mutable std::mutex mutex_;
  std::condition_variable changed_;  // queue, in-flight count or stop flag changed
  std::deque<Job> queue_;
  std::vector<Delivery> done_;
  int in_flight_ = 0;
  bool stopping_ = false;
  FeedbackStats stats_;
  std::vector<std::thread> workers_;
};

}  // namespace lagea::feedback
