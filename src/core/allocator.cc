#include "core/allocator.h"

#include <malloc.h>
#include <unistd.h>

#include "core/error.h"

namespace lagea {

void keep_freed_heap_memory() {
  constexpr int kMmapThreshold = 32 << 20;  // glibc's largest allowed value
  constexpr int kTrimThreshold = 1 << 30;   // trim only when 1 GiB sits free at the top
  mallopt(M_MMAP_THRESHOLD, kMmapThreshold);
  mallopt(M_TRIM_THRESHOLD, kTrimThreshold);
}

double physical_memory_bytes() {
  long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

void check_fits_in_memory(double bytes, const std::string& what) {
  double have = physical_memory_bytes();
  if (have > 0 && bytes > have) {
    constexpr double kGiB = 1 << 30;
    fail("{} needs {:.1f} GiB of memory; this machine has {:.1f} GiB", what, bytes / kGiB,
         have / kGiB);
  }
}

}  // namespace lagea
