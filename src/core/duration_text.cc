#include "core/duration_text.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>

namespace lagea {

std::string duration_text(double seconds) {
  const auto s = static_cast<int64_t>(std::max(seconds, 0.0));
  if (s >= 3600) return fmt::format("{}h{:02}m", s / 3600, s / 60 % 60);
  if (s >= 60) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}s", s);
}

}  // namespace lagea
