// The sub-streams of a run seed, all in one place so no two components share a generator:
// component X draws from Rng::derive(run_seed, X). Numbering is part of every run's numbers:
// changing one changes what a seed produces.
#pragma once

#include <cstdint>

#include "core/rng.h"

namespace lagea {

enum class RngStream : uint64_t {
  kEnvironment = 0,  // env::Environment: the fixed variant's configuration (and, of an episode
                     // seed, the episode's draws)
  kSac = 1,          // the main SAC agent's initialisation and sampling
  kEval = 2,         // the evaluation episodes' seed
  kPlainAgent = 3,   // relay RL's plain agent
  kLoop = 4,         // the training loop: episode seeds, warm-up actions, batches, relay noise
  kMethod = 11,      // the shaping method (heads, stores, relay schedule, key frames)
  kFeedback = 12,    // the reflection backend
  kProbe = 13,       // the reward probe: episode seeds, epsilon draws, its random reference
};

// Every stream, for the test that no two share a number.
constexpr RngStream kAllRngStreams[] = {
    RngStream::kEnvironment, RngStream::kSac,    RngStream::kEval,     RngStream::kPlainAgent,
    RngStream::kLoop,        RngStream::kMethod, RngStream::kFeedback, RngStream::kProbe};

inline Rng stream_rng(int64_t run_seed, RngStream stream) {
  return Rng::derive(static_cast<uint64_t>(run_seed), static_cast<uint64_t>(stream));
}
// The seed a component that seeds itself takes from its stream.
inline uint64_t stream_seed(int64_t run_seed, RngStream stream) {
  return stream_rng(run_seed, stream).next_u64();
}

}  // namespace lagea
