#include "shaping/methods.h"

#include <fmt/ranges.h>

#include <algorithm>

#include "core/error.h"

namespace lagea::shaping {

// Each method file defines its factory; a line in the table below makes it a method.
std::unique_ptr<Method> make_sac(const MethodArgs& args);
std::unique_ptr<Method> make_liv(const MethodArgs& args);
std::unique_ptr<Method> make_liv_proj(const MethodArgs& args);
std::unique_ptr<Method> make_relay(const MethodArgs& args);
std::unique_ptr<Method> make_furl(const MethodArgs& args);
std::unique_ptr<Method> make_furl_no_goal(const MethodArgs& args);
std::unique_ptr<Method> make_lagea(const MethodArgs& args);

namespace {

constexpr MethodInputs kNone{}, kFrames{.frames = true}, kFeedback{true, true};

std::vector<MethodSpec>& table() {
  static std::vector<MethodSpec> methods = {
      {"sac", "SAC on the sparse task reward, no shaping", kNone, make_sac},
      {"liv", "task reward + scaled cosine of raw image and instruction embeddings", kFrames,
       make_liv},
      {"liv-proj", "liv through frozen random projection heads", kFrames, make_liv_proj},
      {"relay", "liv with relay RL (a plain agent takes turns acting)", kFrames, make_relay},
      {"furl", "FuRL: heads aligned by ranking (goal image before a success), relay RL", kFrames,
       make_furl},
      {"furl-no-goal", "FuRL without the goal image's pre-success ranking", kFrames,
       make_furl_no_goal},
      {"lagea", "LaGEA: key frames, feedback alignment, fused delta rewards under adaptive rho",
       kFeedback, make_lagea},
  };
  return methods;
}

}  // namespace

const std::vector<MethodSpec>& method_table() { return table(); }

std::vector<std::string> method_names() {
  std::vector<std::string> names;
  for (const auto& m : table()) names.push_back(m.name);
  return names;
}

const MethodSpec& find_method(const std::string& name) {
  auto it = std::ranges::find(table(), name, &MethodSpec::name);
  if (it == table().end()) {
    fail("unknown method '{}' (expected one of: {})", name, fmt::join(method_names(), ", "));
  }
  return *it;
}

std::unique_ptr<Method> make_method(const std::string& name, const ShapingConfig& config,
                                    const Dims& dims, uint64_t seed) {
  return find_method(name).make({name, config, dims, seed});
}

void register_method(MethodSpec spec) {
  if (std::ranges::find(table(), spec.name, &MethodSpec::name) != table().end()) {
    fail("method '{}' is already in the table", spec.name);
  }
  if (!spec.make) fail("method '{}' has no factory", spec.name);
  if (spec.inputs.feedback && !spec.inputs.frames) {
    fail("method '{}' asks for feedback without frames: key frames need the episode's frames",
         spec.name);
  }
  table().push_back(std::move(spec));
}

}  // namespace lagea::shaping
