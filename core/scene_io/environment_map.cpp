#include "core/scene_io/environment_map.hpp"

#include <filesystem>
#include <map>
#include <mutex>
#include <tuple>

#include <OpenImageIO/imageio.h>

namespace twinlight::core {
namespace {

namespace fs = std::filesystem;

struct CacheKey {
  std::string path;  // canonical
  int64_t mtime = 0;
  uint64_t size = 0;
  bool operator<(const CacheKey& o) const {
    return std::tie(path, mtime, size) < std::tie(o.path, o.mtime, o.size);
  }
};

struct Cache {
  std::mutex mutex;
  std::map<CacheKey, Sh9> entries;
  EnvironmentCacheStats stats;
};

Cache& cache() {
  static Cache c;
  return c;
}

std::string size_text(int w, int h) {
  return std::to_string(w) + "x" + std::to_string(h);
}

// A file that is there and regular, with its cache key; or `<path>: <problem>`.
Result<CacheKey> stat_file(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (st.type() == fs::file_type::not_found) return bad_input(path + ": no such file");
  if (ec) return bad_input(path + ": cannot read: " + ec.message());
  if (fs::is_directory(st)) return bad_input(path + ": is a directory, not a file");
  if (!fs::is_regular_file(st)) return bad_input(path + ": is not a regular file");
  CacheKey key;
  key.size = fs::file_size(path, ec);
  if (ec) return bad_input(path + ": cannot read: " + ec.message());
  key.mtime = static_cast<int64_t>(fs::last_write_time(path, ec).time_since_epoch().count());
  if (ec) return bad_input(path + ": cannot read: " + ec.message());
  fs::path canonical = fs::weakly_canonical(path, ec);
  key.path = ec ? path : canonical.string();
  return key;
}

}  // namespace

Result<EnvironmentImage> read_environment_image(const std::string& path,
                                                uint64_t memory_cap_bytes) {
  Result<CacheKey> file = stat_file(path);
  if (!file) return file.error();
  // The reader's own messages are not asked for (OIIO::geterror): OpenImageIO 2.4 keeps a
  // per-thread copy that LeakSanitizer reports (core/scene_io/texture_decode.cpp).
  auto in = OIIO::ImageInput::open(path);
  if (!in) return bad_input(path + ": cannot read: not an image OpenImageIO knows, or cut short");
  const OIIO::ImageSpec& spec = in->spec();
  const std::string size = size_text(spec.width, spec.height);
  bool floating = spec.format.is_floating_point();
  for (const OIIO::TypeDesc& t : spec.channelformats) floating = floating && t.is_floating_point();
  if (!floating) {
    return bad_input(path + ": not an HDR image (" + std::string(spec.format.c_str()) +
                     " texels; an environment map must have float or half texels, as .hdr and "
                     ".exr do: an 8-bit map clips its sun)");
  }
  if (spec.height < kLatLongMinHeight || spec.width != 2 * spec.height) {
    return bad_input(path + ": not a 2:1 lat-long map of at least 8x4 texels: " + size);
  }
  if (spec.nchannels != 1 && spec.nchannels != 3 && spec.nchannels != 4) {
    return bad_input(path + ": " + std::to_string(spec.nchannels) +
                     " channels (expected 1 (grey), 3 (RGB) or 4 (RGBA))");
  }
  const uint64_t texels = static_cast<uint64_t>(spec.width) * static_cast<uint64_t>(spec.height);
  const int nc = spec.nchannels == 1 ? 1 : 3;
  if (texels > memory_cap_bytes / (3 * sizeof(float))) {
    return bad_input(path + ": " + size + " would take " +
                     std::to_string(texels * 3 * sizeof(float)) +
                     " bytes as float RGB, over the memory cap of " +
                     std::to_string(memory_cap_bytes) + " bytes");
  }
  EnvironmentImage image;
  image.width = spec.width;
  image.height = spec.height;
  image.rgb.resize(texels * 3);
  if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, image.rgb.data(), 3 * sizeof(float))) {
    const std::string why = one_line(in->geterror());
    return bad_input(path + ": cannot read its texels" + (why.empty() ? "" : ": " + why));
  }
  in->close();
  if (nc == 1) {
    for (uint64_t i = 0; i < texels; ++i) {
      image.rgb[3 * i + 1] = image.rgb[3 * i + 2] = image.rgb[3 * i];
    }
  }
  return image;
}

Result<Sh9> load_environment_sh(const std::string& path, uint64_t memory_cap_bytes) {
  Result<CacheKey> key = stat_file(path);
  if (!key) return key.error();
  Cache& c = cache();
  {
    std::lock_guard<std::mutex> lock(c.mutex);
    auto it = c.entries.find(*key);
    if (it != c.entries.end()) {
      ++c.stats.hits;
      return it->second;
    }
  }
  Result<EnvironmentImage> image = read_environment_image(path, memory_cap_bytes);
  if (!image) return image.error();
  Result<Sh9> sh = project_latlong(image->view());
  if (!sh) return bad_input(path + ": " + sh.error().message);
  std::lock_guard<std::mutex> lock(c.mutex);
  ++c.stats.projections;
  c.entries[*key] = *sh;
  return *sh;
}

EnvironmentCacheStats environment_cache_stats() {
  std::lock_guard<std::mutex> lock(cache().mutex);
  return cache().stats;
}

void clear_environment_cache() {
  std::lock_guard<std::mutex> lock(cache().mutex);
  cache().entries.clear();
  cache().stats = {};
}

}  // namespace twinlight::core
