#include "feedback/prompt.h"

#include <fmt/format.h>

#include "feedback/prompt_text.h"
#include "feedback/taxonomy.h"

namespace lagea::feedback {
namespace {

using fmt::arg;
namespace text = prompt_text;

std::string taxonomy_lines() {
  std::string errors, success;
  for (const auto& c : error_codes()) {
    (c.success ? success : errors) += fmt::format("- {}: {}\n", c.code, c.description);
  }
  return fmt::format("{}\n{}{}\n{}", text::kTaxonomyIntro, errors, text::kSuccessCodeIntro,
                     success);
}

std::string episode_lines(const EpisodeRecord& r, const std::string& digest) {
  std::string s = fmt::format(fmt::runtime(text::kEpisode), arg("task", r.task),
                              arg("instruction", r.instruction), arg("outcome", r.outcome()),
                              arg("length", r.length()));
  return s + "\n" + fmt::format(fmt::runtime(text::kHistory), arg("digest", digest));
}

}  // namespace

SchemaLimits limits_for(const EpisodeRecord& record) {
  SchemaLimits l;
  l.task = record.task;
  l.observed_outcome = record.outcome();
  l.episode_length = record.length();
  return l;
}

Prompt build_prompt(const EpisodeRecord& record, const std::string& history_digest, bool freeform) {
  Prompt p;
  std::vector<std::string> blocks;
  if (freeform) {
    p.system = text::kSystemFreeform;
    blocks = {episode_lines(record, history_digest), text::kFreeform};
  } else {
    SchemaLimits limits = limits_for(record);
    p.system = text::kSystem;
    const bool fetch = record.family == "fetch";
    blocks = {fmt::format("{}\n{}\n{}", text::kFewShotIntro,
                          fetch ? text::kFewShotFailureFetch : text::kFewShotFailure,
                          fetch ? text::kFewShotSuccessFetch : text::kFewShotSuccess),
              episode_lines(record, history_digest),
              taxonomy_lines(),
              fmt::format(fmt::runtime(text::kKeyFrames), arg("first", 0),
                          arg("last", record.length() - 1)),
              fmt::format("{}\n{}", text::kSchemaIntro, reflection_schema(limits).dump()),
              text::kSummary};
  }
  p.user.push_back({fmt::format("{}", fmt::join(blocks, "\n\n"))});
  if (!record.frames.empty()) {
    p.user.push_back(
        {fmt::format(fmt::runtime(text::kFramesIntro), arg("count", record.frames.size()))});
    for (const auto& f : record.frames) {
      p.user.push_back({fmt::format(fmt::runtime(text::kFrameLabel), arg("step", f.step))});
      p.user.push_back({"", &f.image});
    }
  }
  p.user.push_back({text::kFinal});
  return p;
}

std::string retry_text(const std::vector<Violation>& violations) {
  std::string lines;
  for (size_t i = 0; i < violations.size(); ++i) {
    std::string line = "- " + violations[i].to_string() + "\n";
    if (lines.size() + line.size() > kRetryNoteBytes) {
      lines += fmt::format("- ({} more)\n", violations.size() - i);
      break;
    }
    lines += line;
  }
  return fmt::format(fmt::runtime(text::kRetry), arg("violations", lines));
}

}  // namespace lagea::feedback
