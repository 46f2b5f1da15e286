// libFuzzer target for the scene-file parser (core/scene_io/scene_file.hpp): any bytes as a
// `*.scene.json`. A relative `gltf` path resolves inside an empty folder made at start-up.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/scene_io/scene_file.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {
std::string g_base_dir;
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  char dir[] = "/tmp/twinlight_scene_fuzz_XXXXXX";
  if (mkdtemp(dir) == nullptr) std::abort();
  g_base_dir = dir;
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  core::LoadOptions options;
  options.memory_cap_bytes = 256ull << 20;
  core::Result<core::Scene> r =
      core::parse_scene_json(text, "fuzz.scene.json", g_base_dir, options);
  if (!r.ok() && r.error().message.find('\n') != std::string::npos) std::abort();
  if (r.ok() && !(r->camera.far > r->camera.near)) std::abort();
  return 0;
}
