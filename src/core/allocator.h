// Process-wide malloc settings for training processes.
#pragma once

namespace lagea {

// Keeps freed heap memory in the process instead of handing it back to the kernel after every
// SAC update. Why: each update allocates and frees tens of 256 KiB activation tensors; glibc's
// defaults return that memory and fault it back in, which perf showed as a quarter of an update
// (bench/sac_update_bench). Allocations above 32 MiB (the replay buffer) still get their own
// mapping. Call once at the start of main.
void keep_freed_heap_memory();

}  // namespace lagea
