// Process-wide malloc settings for training processes.
#pragma once

#include <string>

namespace lagea {

// Keeps freed heap memory in the process instead of handing it back to the kernel after every
// SAC update. Why: each update allocates and frees tens of 256 KiB activation tensors; glibc's
// defaults return that memory and fault it back in, which perf showed as a quarter of an update
// (bench/sac_update_bench). Allocations above 32 MiB (the replay buffer) still get their own
// mapping. Call once at the start of main.
void keep_freed_heap_memory();

// The machine's physical memory in bytes (0 if unknown).
double physical_memory_bytes();

// Refuses, before allocating, a block the machine cannot hold: throws lagea::Error naming `what`
// (e.g. "replay.capacity = 1e11"), the bytes it needs and the machine's memory. A config with a
// huge size would otherwise end in an out-of-memory abort.
void check_fits_in_memory(double bytes, const std::string& what);

}  // namespace lagea
