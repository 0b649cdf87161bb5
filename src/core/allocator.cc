#include "core/allocator.h"

#include <malloc.h>

namespace lagea {

void keep_freed_heap_memory() {
  constexpr int kMmapThreshold = 32 << 20;  // glibc's largest allowed value
  constexpr int kTrimThreshold = 1 << 30;   // trim only when 1 GiB sits free at the top
  mallopt(M_MMAP_THRESHOLD, kMmapThreshold);
  mallopt(M_TRIM_THRESHOLD, kTrimThreshold);
}

}  // namespace lagea
