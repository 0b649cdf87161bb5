#include "feedback/history.h"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

namespace lagea::feedback {

void History::add(const Reflection& reflection) {
  std::lock_guard lock(mutex_);
  auto& q = by_task_[reflection.task];
  q.push_back(reflection);
  while (static_cast<int>(q.size()) > k_) q.pop_front();
}

std::string History::digest(const std::string& task) const {
  std::lock_guard lock(mutex_);
  auto it = by_task_.find(task);
  if (it == by_task_.end() || it->second.empty()) return "none yet.";
  const auto& q = it->second;
  int successes = 0;
  std::vector<std::pair<std::string, int>> counts;  // first-seen order breaks ties
  for (const auto& r : q) {
    if (r.outcome == "success") {
      ++successes;
      continue;
    }
    auto c = std::find_if(counts.begin(), counts.end(),
                          [&](const auto& p) { return p.first == r.primary_error.code; });
    if (c == counts.end())
      counts.emplace_back(r.primary_error.code, 1);
    else
      ++c->second;
  }
  std::stable_sort(counts.begin(), counts.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  if (counts.size() > 3) counts.resize(3);
  std::vector<std::string> top;
  for (const auto& [code, n] : counts) top.push_back(fmt::format("{} x{}", code, n));
  std::string fix = q.back().suggested_fix;
  return fmt::format("{} of the last {}: {} success, {} failure; top errors: {}; last fix: {}",
                     q.size(), k_, successes, q.size() - successes,
                     top.empty() ? "none" : fmt::format("{}", fmt::join(top, ", ")), fix);
}

}  // namespace lagea::feedback
