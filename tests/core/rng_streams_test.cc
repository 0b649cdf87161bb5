// No two components of a run share a generator: the streams of a run seed are distinct numbers,
// so, e.g., the training loop's episode seeds are not the environment's configuration draws.
#include "core/rng_streams.h"

#include <gtest/gtest.h>

#include <set>

namespace lagea {
namespace {

TEST(RngStreams, EveryComponentHasItsOwnStream) {
  std::set<uint64_t> numbers;
  for (RngStream s : kAllRngStreams) numbers.insert(static_cast<uint64_t>(s));
  EXPECT_EQ(numbers.size(), std::size(kAllRngStreams));
  std::set<uint64_t> first_draws;
  for (RngStream s : kAllRngStreams) first_draws.insert(stream_seed(7, s));
  EXPECT_EQ(first_draws.size(), std::size(kAllRngStreams));
}

}  // namespace
}  // namespace lagea
