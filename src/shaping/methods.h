// The method table: every reward method the loop can train, one line each in methods.cc, in the
// paper's table order. `lagea train --method`, its --help, the sweep's defaults, the tests and
// docs/shaping.md all read it. Adding a method: docs/shaping.md#adding-a-method.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "shaping/method.h"

namespace lagea::shaping {

// What a method's factory gets.
struct MethodArgs {
  std::string name;  // the table name (one factory may serve several lines)
  const ShapingConfig& config;
  Dims dims;      // encoder widths
  uint64_t seed;  // the method's own generators derive from it
};

// What the training loop must feed a method.
struct MethodInputs {
  bool frames = false;    // render and embed a frame after every step (Batch::frame_emb_*)
  bool feedback = false;  // reflect on every episode (Batch::feedback_emb, key_weight)
};

struct MethodSpec {
  std::string name;
  std::string description;  // one line, for --help and docs
  MethodInputs inputs;
  std::function<std::unique_ptr<Method>(const MethodArgs&)> make;
};

// The table: built-in methods, then any registered ones.
const std::vector<MethodSpec>& method_table();
std::vector<std::string> method_names();
// The entry of `name`; throws lagea::Error naming the choices for an unknown one.
const MethodSpec& find_method(const std::string& name);
// Builds method `name`; throws lagea::Error for an unknown name or a bad configuration.
std::unique_ptr<Method> make_method(const std::string& name, const ShapingConfig& config,
                                    const Dims& dims, uint64_t seed);
// Adds a method to the table (an extension or a test), before any run uses it; throws
// lagea::Error for a name already taken.
void register_method(MethodSpec spec);

}  // namespace lagea::shaping
