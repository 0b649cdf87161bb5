// A feedback backend turns one finished episode into a reflection (or free text). Backends are
// chosen by spec: "builtin" (the state critic), "openai:<URL>" (an OpenAI-compatible chat
// completions server) or "replay:<RUN>/feedback.jsonl" (a previous run's reflections). A failed
// reflection is "no feedback": never a default filled in.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "feedback/config.h"
#include "feedback/episode_record.h"
#include "feedback/reflection.h"

namespace lagea::feedback {

struct FeedbackResult {
  std::optional<Reflection> reflection;  // structured mode, validated
  std::string free_text;                 // free-form mode
  Provenance provenance;
  std::string failure;  // non-empty: no feedback for this episode, and why

  bool ok() const { return failure.empty(); }
  // What gets embedded: free text, else the summary, else the fix, else the instruction.
  std::string embedding_text(const std::string& instruction) const;
};

class Backend {
 public:
  using AttemptLog = std::function<void(const std::string& line)>;

  virtual ~Backend() = default;
  // Thread-safe. Server and model failures come back as a failed result, never as exceptions.
  virtual FeedbackResult reflect(const EpisodeRecord& record, const std::string& history_digest,
                                 uint64_t episode) const = 0;
  // Abandons the calls in flight (they come back failed at once) and fails later ones: a stopping
  // run does not wait for a hung server. Backends without calls have nothing to abandon.
  virtual void cancel() const {}
  // A line per model call and its outcome (`lagea reflect` prints them: a slow server is not
  // silence); set before the first reflect(). Backends without calls say nothing.
  void set_attempt_log(AttemptLog log) { attempt_log_ = std::move(log); }

 protected:
  void log_attempt(const std::string& line) const {
    if (attempt_log_) attempt_log_(line);
  }

 private:
  AttemptLog attempt_log_;
};

std::unique_ptr<Backend> make_builtin_backend(const FeedbackConfig& config, uint64_t seed);
// `base_url` as in the OpenAI clients, e.g. http://127.0.0.1:8080/v1 (POSTs
// <url>/chat/completions).
std::unique_ptr<Backend> make_openai_backend(const std::string& base_url,
                                             const FeedbackConfig& config);

// "replay:<RUN>/feedback.jsonl": the reflections RUN logged, by episode id (its latency 0, its
// source "replay of ..."); an episode the log lacks gets no feedback. Throws lagea::Error if the
// file cannot be read or is not a feedback log.
std::unique_ptr<Backend> make_replay_backend(const std::string& path);
// Whether the backend of `vlm` looks at frames (a VLM server), so episodes must render them.
bool backend_sees_frames(const std::string& vlm);

// By config.vlm. Throws lagea::Error for an unknown spec or bad config (e.g. a missing API key
// variable).
std::unique_ptr<Backend> make_backend(const FeedbackConfig& config, uint64_t seed);

}  // namespace lagea::feedback
