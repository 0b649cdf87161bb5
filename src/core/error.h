// Two error tiers (see docs/architecture.md):
//  - lagea::Error: expected failures (bad input, missing file, server down). Thrown, caught at the
//    CLI boundary and printed as one line naming the bad value and what was expected.
//  - LAGEA_CHECK: broken invariants (programming errors). Aborts loudly with file:line.
#pragma once

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace lagea {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

template <typename... Args>
[[noreturn]] void fail(fmt::format_string<Args...> format, Args&&... args) {
  throw Error(fmt::format(format, std::forward<Args>(args)...));
}

}  // namespace lagea

#define LAGEA_CHECK(cond)                                                                        \
  do {                                                                                           \
    if (!(cond)) {                                                                               \
      std::fprintf(stderr, "lagea: invariant failed at %s:%d: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                              \
    }                                                                                            \
  } while (0)
