#include "core/rng.h"

#include <sstream>

#include "core/error.h"

namespace lagea {

Rng Rng::derive(uint64_t seed, uint64_t stream) {
  // splitmix64 of (seed, stream) so that nearby seeds give unrelated streams.
  uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return Rng(z ^ (z >> 31));
}

std::string Rng::save() const {
  std::ostringstream out;
  out << engine_;
  return out.str();
}

void Rng::restore(const std::string& state) {
  std::istringstream in(state);
  std::mt19937_64 engine;
  in >> engine;
  if (in.fail()) fail("corrupt random-generator state ({} bytes)", state.size());
  engine_ = engine;
}

}  // namespace lagea
