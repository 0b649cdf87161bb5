// The short history the prompt carries (paper: "a short history from the last K attempts"):
// per task, the last K reflections condensed to one line: outcome counts, top-3 error codes and
// the last suggested fix. Thread-safe: the async worker adds results while others read.
#pragma once

#include <deque>
#include <map>
#include <mutex>
#include <string>

#include "feedback/reflection.h"

namespace lagea::feedback {

class History {
 public:
  explicit History(int k = 10) : k_(k) {}

  void add(const Reflection& reflection);
  // "3 of the last 10: 1 success, 2 failure; top errors: failed_grasp x2; last fix: ..." or
  // "none yet".
  std::string digest(const std::string& task) const;

 private:
  int k_;
  mutable std::mutex mutex_;
  std::map<std::string, std::deque<Reflection>> by_task_;
};

}  // namespace lagea::feedback
