// The shaping hook of every method but `sac` (liv, liv-proj, relay, furl, furl-no-goal, lagea):
// it renders the training camera each step, embeds the frame, keeps the episode's frames for the
// method's key frames, sends finished episodes to the async feedback worker (methods that need
// feedback), writes each reflection to RUN_DIR/feedback.jsonl and its embedding with the key-frame
// weights into the episode's replay rows, and turns each SAC batch into the method's reward.
#pragma once

#include <filesystem>
#include <memory>

#include "experiments/run_config.h"
#include "experiments/shaping_hook.h"

namespace lagea::experiments {

// Throws lagea::Error for an unknown method or a bad encoder/feedback configuration. The
// environment handed to the hook later must be the Meta-World one of config.env.
std::unique_ptr<ShapingHook> make_method_hook(const RunConfig& config,
                                              const std::filesystem::path& run_dir);

// The columns MethodHook adds to metrics.csv, whatever the method (NaN where a method never
// reports one).
const std::vector<std::string>& method_stat_names();

}  // namespace lagea::experiments
