// Seeded random numbers. Every component owns an Rng; nothing uses a global generator.
#pragma once

#include <cstdint>
#include <random>
#include <string>

namespace lagea {

class Rng {
 public:
  explicit Rng(uint64_t seed = 0) : engine_(seed) {}

  // A child stream for component `stream` (e.g. env index), independent of the parent's draws.
  static Rng derive(uint64_t seed, uint64_t stream);

  double uniform(double lo = 0.0, double hi = 1.0) {
    return std::uniform_real_distribution<double>(lo, hi)(engine_);
  }
  double normal(double mean = 0.0, double stddev = 1.0) {
    return std::normal_distribution<double>(mean, stddev)(engine_);
  }
  // Uniform integer in [lo, hi].
  int64_t integer(int64_t lo, int64_t hi) {
    return std::uniform_int_distribution<int64_t>(lo, hi)(engine_);
  }
  bool bernoulli(double p) { return uniform() < p; }
  uint64_t next_u64() { return engine_(); }

  std::mt19937_64& engine() { return engine_; }

  // Exact state as text, for checkpoints; restore() throws lagea::Error on malformed text.
  std::string save() const;
  void restore(const std::string& state);

  bool operator==(const Rng& other) const { return engine_ == other.engine_; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace lagea
