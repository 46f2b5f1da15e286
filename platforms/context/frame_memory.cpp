#include "platforms/context/frame_memory.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>

namespace twinlight::platform {
namespace {

// A /proc/self/status or /proc/meminfo field in kB, as bytes.
std::optional<uint64_t> proc_field(const char* file, const std::string& key) {
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(key + ":", 0) != 0) continue;
    return std::stoull(line.substr(key.size() + 1)) * 1024;
  }
  return std::nullopt;
}

// What a limit leaves: `limit` less what this process already holds of it.
std::optional<uint64_t> left_under(int resource, const char* status_key) {
  rlimit r{};
  if (getrlimit(resource, &r) != 0 || r.rlim_cur == RLIM_INFINITY) return std::nullopt;
  const uint64_t used = proc_field("/proc/self/status", status_key).value_or(0);
  return r.rlim_cur > used ? r.rlim_cur - used : 0;
}

std::string gigabytes(uint64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f GB", double(bytes) / 1e9);
  return text;
}

}  // namespace

std::optional<uint64_t> available_memory_bytes() {
  std::optional<uint64_t> avail = proc_field("/proc/meminfo", "MemAvailable");
  for (auto left : {left_under(RLIMIT_AS, "VmSize"), left_under(RLIMIT_DATA, "VmData")}) {
    if (left) avail = avail ? std::min(*avail, *left) : *left;
  }
  return avail;
}

core::Status check_frame_memory(int width, int height, uint64_t bytes_per_pixel,
                                const char* backend) {
  const std::optional<uint64_t> avail = available_memory_bytes();
  if (!avail) return {};  // nothing to check against: the allocation itself will say
  const uint64_t need = uint64_t(width) * uint64_t(height) * bytes_per_pixel;
  if (need <= *avail) return {};
  return core::bad_input("a " + std::to_string(width) + "x" + std::to_string(height) + " " +
                         backend + " frame needs about " + gigabytes(need) + " of memory (" +
                         std::to_string(bytes_per_pixel) + " bytes a pixel), and " +
                         gigabytes(*avail) + " is available: choose a smaller --size");
}

}  // namespace twinlight::platform
