// Stable 64-bit hashing (FNV-1a): the same bytes give the same value on every platform and run,
// unlike std::hash, so hashed features and cache keys are reproducible.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace lagea::encoders {

inline constexpr uint64_t kFnvOffset = 0xcbf29ce484222325ull;

inline uint64_t fnv1a(const void* data, size_t size, uint64_t hash = kFnvOffset) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < size; ++i) {
    hash ^= bytes[i];
    hash *= 0x100000001b3ull;
  }
  return hash;
}

inline uint64_t fnv1a(std::string_view text, uint64_t hash = kFnvOffset) {
  return fnv1a(text.data(), text.size(), hash);
}

}  // namespace lagea::encoders
