#include "encoders/threads.h"

#include <ATen/Parallel.h>

#include "core/error.h"

namespace lagea::encoders {

void set_torch_threads(int threads) {
  if (threads < 1) fail("torch threads {} is invalid (expected >= 1)", threads);
  at::set_num_threads(threads);
}

}  // namespace lagea::encoders
