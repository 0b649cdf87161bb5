#include "cli/parse.h"

#include <charconv>

#include "core/error.h"

namespace lagea::cli {

std::pair<int, int> parse_size(const std::string& text) {
  auto x = text.find('x');
  int w = 0, h = 0;
  bool ok = x != std::string::npos;
  if (ok) {
    auto r1 = std::from_chars(text.data(), text.data() + x, w);
    auto r2 = std::from_chars(text.data() + x + 1, text.data() + text.size(), h);
    ok = r1.ec == std::errc() && r1.ptr == text.data() + x && r2.ec == std::errc() &&
         r2.ptr == text.data() + text.size();
  }
  if (!ok || w < 1 || h < 1 || w > 4096 || h > 4096) {
    fail("--size '{}' is invalid (expected WxH with 1..4096 pixels per side, e.g. 128x128)", text);
  }
  return {w, h};
}

}  // namespace lagea::cli
