#include "experiments/report_provenance.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "shaping/methods.h"

namespace lagea::experiments {
namespace {

// What gave a run its feedback, in words that say whether a VLM was involved.
std::string feedback_source(const RunProvenance& p) {
  if (p.feedback == "builtin") {
    return "built-in critic: reads simulator state (oracle feedback, not a VLM)";
  }
  if (p.feedback.starts_with("openai:")) {
    return fmt::format("VLM {} at {}", p.vlm_model, p.feedback.substr(7));
  }
  if (p.feedback.starts_with("replay:")) {
    return "reflections replayed from " + p.feedback.substr(7);
  }
  return p.feedback;
}

struct MethodInputsText {
  std::vector<std::string> feedback, image, text, steps, commits, sets;
};

// The inputs of the runs shown as `method` (a method, or an experiment arm's label).
MethodInputsText inputs_of(const Benchmark& b, const std::string& method) {
  MethodInputsText t;
  for (const auto& r : b.runs) {
    if (r.outcome.run.method != method) continue;
    const RunProvenance& p = r.provenance;
    const shaping::MethodInputs in = shaping::find_method(p.method).inputs;
    if (r.outcome.finished) add_distinct(t.steps, std::to_string(r.outcome.steps));
    for (const auto& c : p.commits) add_distinct(t.commits, c);
    add_distinct(t.sets, !p.sets           ? "see its config.toml (not a sweep's run)"
                         : p.sets->empty() ? "none"
                                           : fmt::format("{}", fmt::join(*p.sets, " ")));
    if (!p.has_config) continue;
    add_distinct(t.feedback, in.feedback ? feedback_source(p) : "none (the method takes none)");
    add_distinct(t.image, in.frames ? p.image_encoder : "none (no frames)");
    add_distinct(t.text, in.frames || in.feedback ? p.text_encoder : "none");
  }
  return t;
}

}  // namespace

std::string joined_or(const std::vector<std::string>& values, const char* none) {
  return values.empty() ? none : fmt::format("{}", fmt::join(values, ", "));
}

Table provenance_table(const Benchmark& b) {
  Table t{{"Method", "feedback source", "image encoder", "text encoder", "env steps", "build",
           "--set overrides"},
          {}};
  for (const auto& m : b.methods) {
    MethodInputsText in = inputs_of(b, m);
    t.rows.push_back({m, joined_or(in.feedback, "unknown (no config.toml)"),
                      joined_or(in.image, "unknown"), joined_or(in.text, "unknown"),
                      joined_or(in.steps, "– (none finished)"),
                      joined_or(in.commits, "not recorded"), joined_or(in.sets, "–")});
  }
  return t;
}

std::string machines(const Benchmark& b) {
  std::vector<std::string> seen;
  for (const auto& r : b.runs) {
    const RunProvenance& p = r.provenance;
    for (const auto& host : p.hosts) {
      add_distinct(seen,
                   p.cpus.empty() ? host : fmt::format("{} ({})", host, fmt::join(p.cpus, "; ")));
    }
  }
  return joined_or(seen, "unknown (the runs recorded no where.jsonl)");
}

}  // namespace lagea::experiments
