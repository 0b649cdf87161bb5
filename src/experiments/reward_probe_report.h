// The reward probe's report: a Markdown table per task, a summary over tasks, and JSON.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/reward_probe.h"

namespace lagea::experiments {

// "### task (variant)", what was recorded, and one row per (probed variant, signal).
std::string probe_markdown(const RewardProbeResult& result);
// Per variant and signal: each score's mean over the tasks (tasks where it is defined).
std::string probe_summary_markdown(const std::vector<RewardProbeResult>& results);
nlohmann::json to_json(const RewardProbeResult& result);

}  // namespace lagea::experiments
