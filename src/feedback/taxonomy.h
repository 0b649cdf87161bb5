// The error taxonomy of the paper's appendix "Error Taxonomy": the codes a reflection may use.
// Failures take one of the five error codes (unknown as a last resort); successes take a success
// code (good_grasp in the paper's examples).
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace lagea::feedback {

struct ErrorCode {
  const char* code;
  const char* description;  // shown to the VLM in the prompt
  bool success;             // a success code (only for outcome "success")
};

// Every code, in the paper's table order, then unknown, then the success code.
std::span<const ErrorCode> error_codes();
const ErrorCode* find_code(std::string_view code);  // nullptr if unknown
std::vector<std::string> code_names(bool success);  // failure codes or success codes

namespace codes {
inline constexpr const char* kWrongObject = "wrong_object";
inline constexpr const char* kBadApproach = "bad_approach_direction";
inline constexpr const char* kFailedGrasp = "failed_grasp";
inline constexpr const char* kInsufficientForce = "insufficient_force";
inline constexpr const char* kDriftFromGoal = "drift_from_goal";
inline constexpr const char* kUnknown = "unknown";
inline constexpr const char* kGoodGrasp = "good_grasp";
}  // namespace codes

}  // namespace lagea::feedback
