// environment_map.hpp: an HDR lat-long environment map read from a file (OpenImageIO) and projected
// to radiance SH9 (core/sh/environment.hpp), once per file: a process-wide cache keyed by the
// file's path, modification time and size. The scene file's RIG.environment (docs/scene-file.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/base/error.hpp"
#include "core/sh/environment.hpp"
#include "core/sh/sh.hpp"

namespace twinlight::core {

// A map's texels as read: RGB floats, rows top first (a one-channel map is grey, alpha dropped).
struct EnvironmentImage {
  int width = 0;
  int height = 0;
  std::vector<float> rgb;
  LatLongMap view() const { return {width, height, rgb}; }
};

// Reads `path` (already resolved by the URI policy): it must be an image OpenImageIO reads with
// float or half texels (.hdr, .exr), 2:1, with 1, 3 or 4 channels, whose float RGB fits in
// `memory_cap_bytes` (checked from the header, before decoding). An 8-bit or 16-bit integer image
// is refused: it is display-referred, so its sun is clipped. Errors are `<path>: <problem>`.
Result<EnvironmentImage> read_environment_image(const std::string& path,
                                                uint64_t memory_cap_bytes = 1ull << 30);

// The map's radiance SH9 (read_environment_image, then project_latlong, which refuses negative
// and non-finite texels), from the cache when the same file (path, modification time, size) was
// projected before in this process.
Result<Sh9> load_environment_sh(const std::string& path, uint64_t memory_cap_bytes = 1ull << 30);

struct EnvironmentCacheStats {
  uint64_t projections = 0;  // maps read and projected
  uint64_t hits = 0;         // loads answered from the cache
};
EnvironmentCacheStats environment_cache_stats();
void clear_environment_cache();

}  // namespace twinlight::core
