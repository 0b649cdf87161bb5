// Feedback configuration: which VLM backend, what it is sent, retries and the async worker.
#pragma once

#include <string>

#include "core/bounds.h"
#include "feedback/builtin_critic.h"
#include "net/http_client.h"

namespace lagea::feedback {

struct FeedbackConfig {
  std::string vlm = "builtin";
  std::string model = "Qwen2.5-VL-3B-Instruct";
  std::string mode = "structured";
  int num_frames = 64;
  int history = 10;
  int max_attempts = 10;
  double budget_s = 30;
  std::string on_contradiction = "repair";
  double temperature = 0.5;
  int max_tokens = 2048;
  bool json_schema = true;
  bool retry_with_errors = true;
  int64_t max_reply_bytes = 64 << 10;
  int concurrency = 1;
  int queue_capacity = 4;
  double submit_timeout_s = 0.0;
  int worker_nice = 10;
  CriticConfig critic;
  net::HttpConfig http;

  template <typename V>
  void visit(V& v) {
    v("vlm", vlm,
      "builtin (state critic), openai:<base URL> (chat completions server) or "
      "replay:<RUN>/feedback.jsonl (a run's logged reflections; same task, variant and seed)");
    v("model", model, "model name sent to the server (the paper's VLM)");
    v.choice("mode", mode, {"structured", "freeform"},
             "structured JSON reflection, or free text (ablation Feedback Quality)");
    v("num_frames", num_frames, "frames sent, uniform over the episode (reference: 64)",
      at_least(1));
    v("history", history, "K reflections per task summarised in the prompt (paper: 10)",
      at_least(0));
    v("max_attempts", max_attempts, "VLM calls per episode on schema violations (reference: 10)",
      at_least(1));
    v("budget_s", budget_s,
      "time budget of one reflection over all its attempts: none starts after this many seconds "
      "(worst case: this plus one request's timeout), then the episode has no feedback",
      above(0));
    v.choice("on_contradiction", on_contradiction, {"repair", "retry"},
             "an answer whose outcome contradicts the observed one: repair = take the observed "
             "outcome, keep the rest (counted; one call instead of up to max_attempts, so the "
             "most valid feedback per second), retry = reject it and ask again");
    v("temperature", temperature, "sampling temperature (reference: 0.5)", within(0, 2));
    v("max_tokens", max_tokens, "generation limit (reference: 2048)", at_least(1));
    v("json_schema", json_schema, "send response_format json_schema (constrained decoding)");
    v("retry_with_errors", retry_with_errors,
      "a retry is the original request plus a short note of the last reply's violations");
    v("max_reply_bytes", max_reply_bytes,
      "a longer reply is a violation, neither parsed nor sent back: a reflection is ~1 KB and "
      "max_tokens 2048 about 8 KB",
      at_least(1));
    v("concurrency", concurrency, "worker threads making VLM calls", within(1, 64));
    v("queue_capacity", queue_capacity, "episodes waiting for feedback before submit waits",
      at_least(1));
    v("submit_timeout_s", submit_timeout_s, "wait for queue room, then drop the episode (counted)",
      at_least(0));
    v("worker_nice", worker_nice, "nice level of worker threads: feedback yields to training",
      within(0, 19));
    v.section("critic", critic);
    v.section("http", http);
  }
};

}  // namespace lagea::feedback
