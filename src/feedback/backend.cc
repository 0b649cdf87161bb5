#include "feedback/backend.h"

#include "core/error.h"

namespace lagea::feedback {

std::string FeedbackResult::embedding_text(const std::string& instruction) const {
  if (!free_text.empty()) return free_text;
  if (reflection && !reflection->summary.empty()) return reflection->summary;
  if (reflection && reflection->suggested_fix != kNoFix) return reflection->suggested_fix;
  return instruction;
}

std::unique_ptr<Backend> make_backend(const FeedbackConfig& config, uint64_t seed) {
  if (config.num_frames < 1) fail("feedback num_frames = {} (expected >= 1)", config.num_frames);
  if (config.max_attempts < 1) {
    fail("feedback max_attempts = {} (expected >= 1)", config.max_attempts);
  }
  if (!(config.budget_s > 0)) fail("feedback budget_s = {} (expected > 0)", config.budget_s);
  if (config.critic.noise < 0 || config.critic.noise > 1) {
    fail("feedback critic.noise = {} (expected a probability in [0, 1])", config.critic.noise);
  }
  if (config.vlm == "builtin") return make_builtin_backend(config, seed);
  if (config.vlm.starts_with("openai:")) {
    return make_openai_backend(config.vlm.substr(7), config);
  }
  if (config.vlm.starts_with("replay:")) return make_replay_backend(config.vlm.substr(7));
  fail(
      "unknown VLM spec '{}' (expected builtin, openai:<URL>, e.g. "
      "openai:http://127.0.0.1:8080/v1, or replay:<RUN>/feedback.jsonl)",
      config.vlm);
}

bool backend_sees_frames(const std::string& vlm) { return vlm.starts_with("openai:"); }

}  // namespace lagea::feedback
