// A structured episode reflection (paper appendix "Structured Feedback"), its JSON Schema and its
// validator. One field table in reflection.cc drives the schema sent for constrained decoding,
// the validator and the JSON conversion, so the three cannot disagree.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lagea::feedback {

// Where a reflection came from; ours, never produced by the VLM.
struct Provenance {
  std::string source;  // "builtin critic" or "openai:<url>"
  std::string model;   // VLM model name, or the critic's version
  std::string mode;    // "structured" or "freeform"
  int attempts = 0;    // VLM calls made (schema retries included)
  double latency_s = 0;
  std::vector<std::string> validation_errors;  // violations of the rejected attempts, in order
  bool repaired = false;  // the accepted answer's outcome contradicted the observed one: replaced
};

struct PrimaryError {
  std::string code;         // taxonomy code (feedback/taxonomy.h)
  std::string explanation;  // one sentence
};

struct Reflection {
  std::string task;
  std::string outcome;  // "success" | "failure"
  PrimaryError primary_error;
  std::vector<std::string> secondary_factors;  // failure codes, no duplicates
  std::vector<int> key_frame_indices;          // episode steps, 0..T-1
  std::string suggested_fix;                   // "(n/a)" for successes
  double confidence = 0;                       // [0, 1]
  std::string summary;                         // one sentence
};

inline constexpr const char* kNoFix = "(n/a)";

// What a reflection is checked against: the episode it describes.
struct SchemaLimits {
  std::string task;              // expected task id; "" accepts any non-empty one
  std::string observed_outcome;  // "success"/"failure" as the env saw it; "" accepts either
  int episode_length = 500;      // key frames must lie in [0, episode_length)
  int min_key_frames = 1;        // the prompt asks for 1-3
  int max_key_frames = 3;
  int max_text_chars = 1000;  // a sentence; longer text is a rambling model
};

enum class ViolationKind {
  not_json,
  not_object,
  missing_field,
  unexpected_field,
  wrong_type,
  empty_text,
  too_long,
  unknown_code,
  code_outcome_mismatch,  // success code on a failure or vice versa
  duplicate,
  count,         // too few / too many key frames
  out_of_range,  // confidence outside [0,1], frame outside the episode
  task_mismatch,
  outcome_mismatch,  // contradicts the outcome observed in the env
};
const char* to_string(ViolationKind kind);

struct Violation {
  ViolationKind kind;
  std::string path;               // JSON pointer, e.g. "/primary_error/code"
  std::string message;            // names the bad value and what was expected
  std::string to_string() const;  // "/path: message"
};

// Every violation of `json` against the schema and `limits` (empty: valid).
std::vector<Violation> validate(const nlohmann::json& json, const SchemaLimits& limits);

struct ParseResult {
  std::optional<Reflection> reflection;  // set iff violations is empty
  std::vector<Violation> violations;
  bool repaired = false;  // prose around a fenced block dropped, or the outcome replaced
};
// Parses model output (a JSON object, optionally inside a ``` fence, or a fenced block with prose
// around it: repaired) and validates it. With
// `repair_outcome`, an outcome of success|failure that contradicts limits.observed_outcome is
// replaced by it before validation (the rest must then hold for the observed outcome).
ParseResult parse_reflection(std::string_view text, const SchemaLimits& limits,
                             bool repair_outcome = false);

// The JSON Schema for constrained decoding (task and frame range pinned when limits give them).
// Ordered: grammar-constrained decoders generate properties in the order the schema lists them,
// and the paper's order puts the diagnosis before the summary.
nlohmann::ordered_json reflection_schema(const SchemaLimits& limits);

// The schema fields only (what the VLM writes), in schema order; provenance is separate.
nlohmann::ordered_json to_json(const Reflection& reflection);
nlohmann::ordered_json to_json(const Provenance& provenance);
// Reads a reflection that already passed validate(); LAGEA_CHECKs the shape.
Reflection reflection_from_json(const nlohmann::json& json);

}  // namespace lagea::feedback
