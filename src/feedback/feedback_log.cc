#include "feedback/feedback_log.h"

#include "core/error.h"

namespace lagea::feedback {

nlohmann::ordered_json delivery_json(const Delivery& d) {
  nlohmann::ordered_json j;
  j["episode"] = d.episode;
  j["task"] = d.task;
  j["ok"] = d.result.ok();
  if (!d.result.ok()) j["failure"] = d.result.failure;
  if (d.result.reflection) j["reflection"] = to_json(*d.result.reflection);
  if (!d.result.free_text.empty()) j["free_text"] = d.result.free_text;
  j["provenance"] = to_json(d.result.provenance);
  return j;
}

FeedbackLog::FeedbackLog(const std::string& path) : path_(path), out_(path, std::ios::app) {
  if (!out_) fail("cannot open feedback log '{}' for appending", path);
}

void FeedbackLog::write(const Delivery& delivery) {
  // text from servers is sanitised where it enters; `replace` keeps a line written whatever slips
  // by
  std::string line = delivery_json(delivery).dump(-1, ' ', false,
                                                  nlohmann::ordered_json::error_handler_t::replace);
  std::lock_guard lock(mutex_);
  out_ << line << '\n';
  out_.flush();
  if (!out_) fail("cannot write feedback log '{}'", path_);
}

}  // namespace lagea::feedback
