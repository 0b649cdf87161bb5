// libtorch's intra-op thread pool is process-wide; whoever owns the process (a CLI command, the
// trainer) sets it once. Default libtorch uses 1 thread here (see reference/platform.md).
#pragma once

namespace lagea::encoders {

// Throws lagea::Error for threads < 1.
void set_torch_threads(int threads);

}  // namespace lagea::encoders
