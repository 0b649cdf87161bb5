// The "replay:<RUN>/feedback.jsonl" backend: the reflections a previous run logged, served by
// episode id, so a run can be repeated (or its feedback reused) without the VLM that wrote them.
// Only a run of the same task, variant and seed has the same episodes; the training pipeline
// checks that against RUN/config.toml before it starts (experiments::validate).
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "feedback/backend.h"

namespace lagea::feedback {

namespace {

Provenance provenance_from_json(const nlohmann::json& j, const std::string& path) {
  return {"replay of " + j.at("source").get<std::string>() + " (" + path + ")",
          j.at("model").get<std::string>(),
          j.at("mode").get<std::string>(),
          j.at("attempts").get<int>(),
          0.0,  // nothing was asked
          j.at("validation_errors").get<std::vector<std::string>>(),
          j.at("repaired").get<bool>()};
}

// One feedback.jsonl line (feedback_log.h's delivery_json) back as the result it recorded.
FeedbackResult result_from_json(const nlohmann::json& j, const std::string& path) {
  FeedbackResult out;
  if (!j.at("ok").get<bool>()) out.failure = j.at("failure").get<std::string>();
  if (j.contains("reflection")) out.reflection = reflection_from_json(j.at("reflection"));
  out.free_text = j.value("free_text", "");
  out.provenance = provenance_from_json(j.at("provenance"), path);
  return out;
}

class ReplayBackend final : public Backend {
 public:
  explicit ReplayBackend(const std::string& path) : path_(path) {
    std::ifstream in(path);
    if (!in)
      fail("feedback.vlm 'replay:{}': cannot read it (expected a run's feedback.jsonl)", path);
    int n = 0;
    for (std::string line; std::getline(in, line);) {
      ++n;
      try {
        auto j = nlohmann::json::parse(line);
        task_ = j.at("task").get<std::string>();
        results_[j.at("episode").get<uint64_t>()] = result_from_json(j, path);  // the last wins
      } catch (const nlohmann::json::exception& e) {
        fail("feedback.vlm 'replay:{}' line {}: not a feedback.jsonl line ({})", path, n, e.what());
      }
    }
  }

  FeedbackResult reflect(const EpisodeRecord& record, const std::string&,
                         uint64_t episode) const override {
    FeedbackResult out;
    out.provenance.source = "replay (" + path_ + ")";
    if (record.task != task_) {
      out.failure = "the replayed log is of task " + task_ + ", this episode of " + record.task;
    } else if (auto it = results_.find(episode); it != results_.end()) {
      out = it->second;
    } else {
      out.failure = "the replayed log has no reflection of episode " + std::to_string(episode);
    }
    return out;
  }

 private:
  std::string path_, task_;
  std::map<uint64_t, FeedbackResult> results_;
};

}  // namespace

std::unique_ptr<Backend> make_replay_backend(const std::string& path) {
  return std::make_unique<ReplayBackend>(path);
}

}  // namespace lagea::feedback
