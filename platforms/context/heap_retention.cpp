#include "platforms/context/heap_retention.hpp"

#include <cstdlib>  // defines __GLIBC__ where the C library is glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace twinlight::platform {

bool retain_freed_heap() {
#if defined(__GLIBC__)
  // A fixed mmap threshold (the largest glibc takes on 64-bit) keeps large bins off mmap, whose
  // blocks go back to the kernel on every free; the trim threshold keeps the heap's top.
  constexpr int kMmapThreshold = 32 << 20;
  constexpr int kTrimThreshold = 256 << 20;
  return mallopt(M_MMAP_THRESHOLD, kMmapThreshold) == 1 &&
         mallopt(M_TRIM_THRESHOLD, kTrimThreshold) == 1;
#else
  return false;
#endif
}

}  // namespace twinlight::platform
