// The "builtin" backend: the state critic behind the Backend interface.
#include <chrono>

#include "feedback/backend.h"
#include "feedback/builtin_critic.h"

namespace lagea::feedback {

namespace {

class BuiltinBackend final : public Backend {
 public:
  BuiltinBackend(CriticConfig config, bool freeform, uint64_t seed)
      : config_(config), freeform_(freeform), seed_(seed) {}

  FeedbackResult reflect(const EpisodeRecord& record, const std::string&,
                         uint64_t episode) const override {
    auto start = std::chrono::steady_clock::now();
    FeedbackResult out;
    Reflection r = critique(record, config_, seed_, episode);
    if (freeform_) {
      // free text as a VLM would write it: what happened, then what to change
      out.free_text = r.primary_error.explanation;
      if (r.suggested_fix != kNoFix) out.free_text += " " + r.suggested_fix;
    } else {
      out.reflection = std::move(r);
    }
    out.provenance = {
        kBuiltinSource,
        kBuiltinModel,
        freeform_ ? "freeform" : "structured",
        1,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
        {}};
    return out;
  }

 private:
  CriticConfig config_;
  bool freeform_;
  uint64_t seed_;
};

}  // namespace

std::unique_ptr<Backend> make_builtin_backend(const FeedbackConfig& config, uint64_t seed) {
  return std::make_unique<BuiltinBackend>(config.critic, config.mode == "freeform", seed);
}

}  // namespace lagea::feedback
