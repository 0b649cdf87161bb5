// One long-lived worker thread for a job that overlaps the caller's own work: the method runner
// trains the projection heads on it while the trainer updates SAC on the other core.
#pragma once

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace lagea::experiments {

class SideThread {
 public:
  // `init` runs first on the new thread (per-thread settings such as libtorch's thread count).
  explicit SideThread(std::function<void()> init);
  ~SideThread();  // waits for the running job
  SideThread(const SideThread&) = delete;
  SideThread& operator=(const SideThread&) = delete;

  // Starts `job`; a job still running is waited for first.
  void run(std::function<void()> job);
  // Blocks until the job is done; rethrows what it threw.
  void wait();
  // Seconds spent running jobs so far (StageClock's side columns).
  double busy_s() const;

 private:
  void loop(const std::function<void()>& init);

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::function<void()> job_;
  bool busy_ = false, stopping_ = false;
  std::exception_ptr error_;
  double busy_s_ = 0;
  std::thread thread_;
};

}  // namespace lagea::experiments
