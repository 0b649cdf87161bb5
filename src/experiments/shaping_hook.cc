#include "experiments/shaping_hook.h"

#include <fmt/format.h>

#include <algorithm>

#include "core/error.h"
#include "experiments/method_hook.h"
#include "shaping/method.h"

namespace lagea::experiments {

const std::string& SparseRewardHook::method() const {
  static const std::string name = "sac";
  return name;
}

void SparseRewardHook::reward(const learn::Batch& batch, int64_t, std::span<float> reward,
                              std::span<double>) {
  std::copy(batch.reward.begin(), batch.reward.end(), reward.begin());
}

const std::vector<std::string>& hook_methods() { return shaping::method_names(); }

std::unique_ptr<ShapingHook> make_hook(const std::string& method) {
  if (method == "sac") return std::make_unique<SparseRewardHook>();
  bool known = std::ranges::find(hook_methods(), method) != hook_methods().end();
  if (known) fail("method '{}' needs the run's configuration: make_hook(config, run_dir)", method);
  fail("unknown --method '{}' (available: {})", method, fmt::join(hook_methods(), ", "));
}

std::unique_ptr<ShapingHook> make_hook(const RunConfig& config,
                                       const std::filesystem::path& run_dir) {
  if (config.train.method == "sac") return make_hook(config.train.method);
  return make_method_hook(config, run_dir);
}

}  // namespace lagea::experiments
