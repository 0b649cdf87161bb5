// The range a numeric config key accepts, declared beside the key in its component's visit():
// v("lr", lr, "Adam step size", above(0)). Kept apart from core/config.h so that every
// component's config header can name ranges without pulling in the TOML machinery.
#pragma once

#include <limits>
#include <string>

namespace lagea {

// The values a numeric key accepts: [min, max], or (min, max] when min_open.
struct Bounds {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool declared = false;  // false: the field named no range (a test requires one everywhere)

  bool contains(double v) const { return (min_open ? v > min : v >= min) && v <= max; }
  std::string text() const;  // "> 0", ">= 1", "in [0, 1]", "any"
};
inline Bounds at_least(double min) { return {.min = min, .declared = true}; }
inline Bounds above(double min) { return {.min = min, .min_open = true, .declared = true}; }
inline Bounds within(double min, double max) { return {.min = min, .max = max, .declared = true}; }
inline Bounds any_value() { return {.declared = true}; }

}  // namespace lagea
