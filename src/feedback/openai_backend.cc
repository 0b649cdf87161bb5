// The "openai:<URL>" backend: an OpenAI-compatible /chat/completions server (llama.cpp server,
// vLLM, Ollama) sees the prompt and the frames as base64 PNG data URLs and answers under
// response_format json_schema. Each reply is validated; a violation is retried up to
// max_attempts within budget_s (the first request plus a note of the violations), then the
// episode has no feedback. An outcome that contradicts
// the observed one is repaired (on_contradiction = repair) instead of retried.
#include <fmt/format.h>

#include <chrono>

#include "feedback/backend.h"
#include "feedback/prompt.h"
#include "net/base64.h"
#include "net/http_client.h"

namespace lagea::feedback {
namespace {

using json = nlohmann::ordered_json;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

json user_content(const Prompt& prompt) {
  json parts = json::array();
  for (const auto& part : prompt.user) {
    if (part.image == nullptr) {
      parts.push_back({{"type", "text"}, {"text", part.text}});
      continue;
    }
    std::string url =
        "data:image/png;base64," + net::base64_encode(render::encode_png(*part.image));
    parts.push_back({{"type", "image_url"}, {"image_url", {{"url", std::move(url)}}}});
  }
  return parts;
}

// choices[0].message.content, or nullopt for a reply of the wrong shape.
std::optional<std::string> reply_text(const json& body) {
  if (!body.is_object() || !body.contains("choices") || !body["choices"].is_array() ||
      body["choices"].empty()) {
    return std::nullopt;
  }
  const json& choice = body["choices"][0];
  if (!choice.is_object() || !choice.contains("message") || !choice["message"].is_object()) {
    return std::nullopt;
  }
  const json& content = choice["message"].value("content", json());
  if (!content.is_string()) return std::nullopt;
  return content.get<std::string>();
}

class OpenAiBackend final : public Backend {
 public:
  OpenAiBackend(const std::string& base_url, const FeedbackConfig& config)
      : config_(config),
        client_(base_url, config.http),
        source_("openai:" + base_url),
        repair_outcome_(config.on_contradiction == "repair") {}

  FeedbackResult reflect(const EpisodeRecord& record, const std::string& history_digest,
                         uint64_t) const override {
    auto start = std::chrono::steady_clock::now();
    bool freeform = config_.mode == "freeform";
    FeedbackResult out;
    out.provenance = {source_, config_.model, config_.mode, 0, 0, {}};
    SchemaLimits limits = limits_for(record);
    Prompt prompt = build_prompt(record, history_digest, freeform);
    const json first = base_request(prompt, limits, freeform);
    json request = first;
    for (int attempt = 1; attempt <= config_.max_attempts; ++attempt) {
      if (seconds_since(start) > config_.budget_s) {
        out.failure = fmt::format("gave up after {:.1f} s (budget_s {}) and {} attempt(s)",
                                  seconds_since(start), config_.budget_s, attempt - 1);
        break;
      }
      out.provenance.attempts = attempt;
      log_attempt(fmt::format(
          "attempt {}/{}: asking {} ({:.0f} s so far; a reply may take up to {:g} s, x{} on "
          "transport errors)",
          attempt, config_.max_attempts, source_, seconds_since(start), config_.http.read_timeout_s,
          config_.http.max_attempts));
      net::HttpResponse http = client_.post_json_ordered("/chat/completions", request);
      if (!http.ok()) {
        out.failure = http.error;  // the client already retried transport failures
        log_attempt(fmt::format("attempt {}: {}", attempt, out.failure));
        break;
      }
      std::vector<Violation> violations;
      auto text = reply_text(http.body);
      if (text) *text = client_.redacted(std::move(*text));
      if (!text) {
        violations.push_back({ViolationKind::not_object, "",
                              "server reply has no choices[0].message.content string"});
      } else if (static_cast<int64_t>(text->size()) > config_.max_reply_bytes) {
        violations.push_back({ViolationKind::too_long, "",
                              fmt::format("reply of {} bytes exceeds feedback.max_reply_bytes {}",
                                          text->size(), config_.max_reply_bytes)});
      } else if (freeform) {
        if (text->find_first_not_of(" \t\r\n") != std::string::npos) {
          out.free_text = *text;
          break;
        }
        violations.push_back({ViolationKind::empty_text, "", "free-form reply is empty"});
      } else {
        ParseResult parsed = parse_reflection(*text, limits, repair_outcome_);
        if (parsed.reflection) {
          out.reflection = std::move(parsed.reflection);
          out.provenance.repaired = parsed.repaired;
          break;
        }
        violations = std::move(parsed.violations);
      }
      for (const auto& v : violations) {
        out.provenance.validation_errors.push_back(
            fmt::format("attempt {}: {}", attempt, v.to_string()));
      }
      log_attempt(fmt::format("attempt {}: rejected after {:.1f} s, {} violation(s){}", attempt,
                              seconds_since(start), violations.size(),
                              violations.empty() ? "" : ", first " + violations[0].to_string()));
      // the first request and a capped note: retries never grow with the replies
      if (config_.retry_with_errors && attempt < config_.max_attempts) {
        request = first;
        request["messages"].push_back({{"role", "user"}, {"content", retry_text(violations)}});
      }
    }
    if (out.failure.empty() && !out.reflection && out.free_text.empty()) {
      out.failure = fmt::format("no valid reflection after {} attempt(s)", config_.max_attempts);
    }
    out.provenance.latency_s = seconds_since(start);
    return out;
  }

  void cancel() const override { client_.cancel(); }

 private:
  json base_request(const Prompt& prompt, const SchemaLimits& limits, bool freeform) const {
    json request = {{"model", config_.model},
                    {"temperature", config_.temperature},
                    {"max_tokens", config_.max_tokens},
                    {"messages",
                     {{{"role", "system"}, {"content", prompt.system}},
                      {{"role", "user"}, {"content", user_content(prompt)}}}}};
    if (!freeform && config_.json_schema) {
      request["response_format"] = {
          {"type", "json_schema"},
          {"json_schema",
           {{"name", "reflection"}, {"strict", true}, {"schema", reflection_schema(limits)}}}};
    }
    return request;
  }

  FeedbackConfig config_;
  net::HttpJsonClient client_;
  std::string source_;
  bool repair_outcome_;  // on_contradiction = repair
};

}  // namespace

std::unique_ptr<Backend> make_openai_backend(const std::string& base_url,
                                             const FeedbackConfig& config) {
  return std::make_unique<OpenAiBackend>(base_url, config);
}

}  // namespace lagea::feedback
