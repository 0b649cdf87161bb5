#include "experiments/side_thread.h"

#include <chrono>
#include <utility>

namespace lagea::experiments {

SideThread::SideThread(std::function<void()> init)
    : thread_([this, init = std::move(init)] { loop(init); }) {}

SideThread::~SideThread() {
  {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return !busy_; });
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void SideThread::run(std::function<void()> job) {
  wait();
  {
    std::lock_guard lock(mutex_);
    job_ = std::move(job);
    busy_ = true;
  }
  changed_.notify_all();
}

void SideThread::wait() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return !busy_; });
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

double SideThread::busy_s() const {
  std::lock_guard lock(mutex_);
  return busy_s_;
}

void SideThread::loop(const std::function<void()>& init) {
  if (init) init();
  std::unique_lock lock(mutex_);
  while (true) {
    changed_.wait(lock, [&] { return busy_ || stopping_; });
    if (stopping_) return;
    std::function<void()> job = std::move(job_);
    lock.unlock();
    std::exception_ptr error;
    auto start = std::chrono::steady_clock::now();
    try {
      job();
    } catch (...) {
      error = std::current_exception();
    }
    auto seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start);
    lock.lock();
    busy_s_ += seconds.count();
    error_ = error;
    busy_ = false;
    changed_.notify_all();
  }
}

}  // namespace lagea::experiments
