// feedback.jsonl in a run directory: one JSON line per delivered episode with its reflection (or
// free text, or the reason there is none) and its provenance. Lines are flushed as written, so
// a crashed run keeps what it had. Thread-safe.
#pragma once

#include <fstream>
#include <mutex>
#include <string>

#include "feedback/async_feedback.h"

namespace lagea::feedback {

// The line written for `delivery` (also what `lagea reflect --json` prints).
nlohmann::ordered_json delivery_json(const Delivery& delivery);

class FeedbackLog {
 public:
  // Appends to `path`; throws lagea::Error if it cannot be opened.
  explicit FeedbackLog(const std::string& path);
  void write(const Delivery& delivery);

 private:
  std::string path_;
  std::mutex mutex_;
  std::ofstream out_;
};

}  // namespace lagea::feedback
