#include "feedback/taxonomy.h"

#include <array>

namespace lagea::feedback {
namespace {

constexpr std::array<ErrorCode, 7> kCodes = {{
    {codes::kWrongObject, "Interacted with the wrong object.", false},
    {codes::kBadApproach, "Approached object from a wrong angle/direction.", false},
    {codes::kFailedGrasp,
     "Contact without a stable grasp; slipped or never closed gripper appropriately.", false},
    {codes::kInsufficientForce, "Touched correct object but did not exert proper motion/force.",
     false},
    {codes::kDriftFromGoal, "Trajectories drifted away from the goal, no course correction.",
     false},
    {codes::kUnknown, "None of the above fits (last resort).", false},
    {codes::kGoodGrasp, "Success: the task was achieved.", true},
}};

}  // namespace

std::span<const ErrorCode> error_codes() { return kCodes; }

const ErrorCode* find_code(std::string_view code) {
  for (const auto& c : kCodes) {
    if (code == c.code) return &c;
  }
  return nullptr;
}

std::vector<std::string> code_names(bool success) {
  std::vector<std::string> names;
  for (const auto& c : kCodes) {
    if (c.success == success) names.emplace_back(c.code);
  }
  return names;
}

}  // namespace lagea::feedback
