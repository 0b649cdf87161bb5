// Assembles the reflection prompt in the paper's order: output-only-JSON instruction (system),
// two few-shot examples, the episode (task, instruction, observed outcome), the history digest,
// the taxonomy, "cite 1-3 key frames", the schema, the summary sentence, then the frames, each
// labelled with its step. Free-form mode keeps the frames and drops schema and taxonomy.
#pragma once

#include <string>
#include <vector>

#include "feedback/episode_record.h"
#include "feedback/reflection.h"

namespace lagea::feedback {

// One piece of the user message: text, or an image (pointing into the EpisodeRecord).
struct PromptPart {
  std::string text;
  const render::Image* image = nullptr;
};

struct Prompt {
  std::string system;
  std::vector<PromptPart> user;
};

// The checks a reply to this episode must pass (task, observed outcome, episode length).
SchemaLimits limits_for(const EpisodeRecord& record);

Prompt build_prompt(const EpisodeRecord& record, const std::string& history_digest, bool freeform);

// The user text that asks for a corrected reply after `violations`, listing them up to
// kRetryNoteBytes (a violation may quote the reply: the note stays short whatever it was).
constexpr size_t kRetryNoteBytes = 1000;
std::string retry_text(const std::vector<Violation>& violations);

}  // namespace lagea::feedback
