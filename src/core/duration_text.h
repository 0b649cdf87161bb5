// A duration for progress lines: "42s", "3m07s", "2h05m" (whole seconds, truncated, so a
// remainder never prints as "60s").
#pragma once

#include <string>

namespace lagea {

std::string duration_text(double seconds);

}  // namespace lagea
