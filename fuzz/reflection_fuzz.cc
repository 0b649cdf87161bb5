// libFuzzer target: model output of any shape goes through the reflection parser and validator.
// Beyond "no crash", it checks one property: whatever the parser accepts re-validates cleanly.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "feedback/reflection.h"

namespace {

void check(std::string_view text, const lagea::feedback::SchemaLimits& limits) {
  auto result = lagea::feedback::parse_reflection(text, limits);
  if (result.reflection.has_value() != result.violations.empty()) std::abort();
  if (result.reflection) {
    nlohmann::json again(lagea::feedback::to_json(*result.reflection));
    if (!lagea::feedback::validate(again, limits).empty()) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  lagea::feedback::SchemaLimits pinned;
  pinned.task = "door-open-v2";
  pinned.observed_outcome = "failure";
  check(text, pinned);
  check(text, lagea::feedback::SchemaLimits{});
  return 0;
}
