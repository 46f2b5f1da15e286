// frame_memory.hpp: whether a frame of a given size fits the memory this process may still use,
// checked before a context is made. A frame larger than that used to end in std::bad_alloc (or
// the kernel's OOM killer) halfway through the first render; now it is one line before it starts.
#pragma once

#include <cstdint>
#include <optional>

#include "core/base/error.hpp"

namespace twinlight::platform {

// What one pixel of a frame costs a backend with every AOV it makes read back: the slope of peak
// resident memory from 512x512 to 2048x2048 under llvmpipe (whose buffers are all in system
// memory), rounded up. Measured 218 and 90 bytes with every GPU AOV; 151 and 32 for colour alone.
inline constexpr uint64_t kModernBytesPerPixel = 220;
inline constexpr uint64_t kLegacyBytesPerPixel = 90;

// The bytes this process may still allocate: the kernel's MemAvailable, lowered by RLIMIT_AS or
// RLIMIT_DATA where either is set. nullopt where neither can be read.
std::optional<uint64_t> available_memory_bytes();

// Bad input (exit 2) when `width` x `height` at `bytes_per_pixel` needs more than is available.
core::Status check_frame_memory(int width, int height, uint64_t bytes_per_pixel,
                                const char* backend);

}  // namespace twinlight::platform
