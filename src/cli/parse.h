// Parsing helpers for command-line values; errors name the bad value and what was expected.
#pragma once

#include <string>
#include <utility>

namespace lagea::cli {

// "WxH" -> (W, H), each 1..4096.
std::pair<int, int> parse_size(const std::string& text);

}  // namespace lagea::cli
