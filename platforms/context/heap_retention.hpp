// heap_retention.hpp: keeps the memory a GL session frees inside the process. llvmpipe allocates
// each pass's binned triangles and frees them when the pass is rasterised; glibc then gave the
// heap's free top back to the kernel (anything over 128 kB, or a dynamic threshold) and the next
// pass faulted the same pages in again. On the 400-block town that was 346k page faults in a
// 20-frame bench, and up to half of its frame time (docs/performance.md, "Freed memory").
#pragma once

namespace twinlight::platform {

// With glibc: blocks under 32 MiB come from the heap, and up to 256 MiB of free heap stays
// mapped. Process-wide, so open_session() calls it only where SessionDesc::retain_freed_memory
// asks. False where the C library has no such setting (the session goes on as before).
bool retain_freed_heap();

}  // namespace twinlight::platform
