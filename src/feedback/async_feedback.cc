#include "feedback/async_feedback.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>

#include "core/error.h"

namespace lagea::feedback {

using Seconds = std::chrono::duration<double>;

AsyncFeedback::AsyncFeedback(std::shared_ptr<const Backend> backend, const FeedbackConfig& config,
                             Callback on_delivery)
    : backend_(std::move(backend)),
      capacity_(config.queue_capacity),
      submit_timeout_s_(config.submit_timeout_s),
      on_delivery_(std::move(on_delivery)),
      history_(config.history) {
  LAGEA_CHECK(backend_ != nullptr);
  if (config.concurrency < 1 || config.queue_capacity < 1 || config.submit_timeout_s < 0) {
    fail(
        "feedback concurrency {} / queue_capacity {} / submit_timeout_s {} (expected >= 1, >= 1, "
        ">= 0)",
        config.concurrency, config.queue_capacity, config.submit_timeout_s);
  }
  if (config.worker_nice < 0 || config.worker_nice > 19) {
    fail("feedback worker_nice = {} (expected 0..19)", config.worker_nice);
  }
  int nice = config.worker_nice;
  for (int i = 0; i < config.concurrency; ++i) workers_.emplace_back([this, nice] { work(nice); });
}

AsyncFeedback::~AsyncFeedback() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    stats_.dropped += static_cast<int64_t>(queue_.size());
    queue_.clear();
  }
  changed_.notify_all();
  backend_->cancel();  // a hung server must not hold the run's exit (issue 19)
  for (auto& w : workers_) w.join();
}

bool AsyncFeedback::submit(uint64_t episode, EpisodeRecord record) {
  std::unique_lock lock(mutex_);
  bool room = changed_.wait_for(lock, Seconds(submit_timeout_s_),
                                [&] { return static_cast<int>(queue_.size()) < capacity_; });
  if (!room) {
    ++stats_.dropped;
    return false;
  }
  queue_.push_back({episode, std::move(record)});
  ++stats_.submitted;
  lock.unlock();
  changed_.notify_all();
  return true;
}

std::vector<Delivery> AsyncFeedback::poll() {
  std::lock_guard lock(mutex_);
  return std::exchange(done_, {});
}

bool AsyncFeedback::wait_idle(double timeout_s) {
  std::unique_lock lock(mutex_);
  return changed_.wait_for(lock, Seconds(timeout_s),
                           [&] { return queue_.empty() && in_flight_ == 0; });
}

bool AsyncFeedback::wait_for(uint64_t episode, double timeout_s) {
  std::unique_lock lock(mutex_);
  return changed_.wait_for(lock, Seconds(timeout_s), [&] {
    return std::any_of(done_.begin(), done_.end(),
                       [&](const Delivery& d) { return d.episode == episode; });
  });
}

FeedbackStats AsyncFeedback::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

Delivery AsyncFeedback::run(Job& job) const {
  Delivery d{job.episode, job.record.task, job.record.instruction, {}};
  try {
    d.result = backend_->reflect(job.record, history_.digest(job.record.task), job.episode);
  } catch (const Error& e) {
    // e.g. a frame that cannot be encoded: no feedback for this episode, training goes on
    d.result.failure = e.what();
  }
  return d;
}

void AsyncFeedback::work(int nice) {
  // Linux gives each thread its own nice value: PNG encoding and JSON work then only use CPU
  // the collector and learner leave idle. Failure to lower priority is harmless.
  if (nice > 0) setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), nice);
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      job = std::move(queue_.front());
      queue_.pop_front();
      ++in_flight_;
    }
    changed_.notify_all();  // room in the queue for a waiting submit()
    Delivery d = run(job);
    if (d.result.reflection) history_.add(*d.result.reflection);
    if (on_delivery_) on_delivery_(d);
    {
      std::lock_guard lock(mutex_);
      ++stats_.delivered;
      if (!d.result.ok()) ++stats_.failed;
      done_.push_back(std::move(d));
      --in_flight_;
    }
    changed_.notify_all();
  }
}

}  // namespace lagea::feedback
