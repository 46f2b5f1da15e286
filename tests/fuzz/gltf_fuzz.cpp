// libFuzzer target for the glTF loader (core/scene_io/gltf_loader.hpp), through its in-memory entry point.
// An input is read as a `.glb` when its size is odd and as a `.gltf` when even (a GLB is also known
// by its magic), so both paths see every mutation. External URIs resolve inside an empty folder
// made at start-up: the loader's URI policy keeps everything else out of reach.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "core/scene_io/gltf_loader.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {
std::string g_model_dir;
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  char dir[] = "/tmp/twinlight_gltf_fuzz_XXXXXX";
  if (mkdtemp(dir) == nullptr) std::abort();
  g_model_dir = dir;
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  core::LoadOptions options;
  options.memory_cap_bytes = 256ull << 20;  // below the fuzzer's -rss_limit_mb=2048
  const std::string path = g_model_dir + ((size % 2) ? "/fuzz.glb" : "/fuzz.gltf");
  core::Result<core::Scene> r = core::load_gltf_from_memory(
      std::string_view(reinterpret_cast<const char*>(data), size), path, g_model_dir, options);
  if (r.ok()) {
    // What a renderer would then walk: every reference must be in range.
    for (const core::Object& o : r->objects) {
      if (static_cast<size_t>(o.mesh) >= r->meshes.size()) std::abort();
      if (static_cast<size_t>(o.material) >= r->materials.size()) std::abort();
    }
    for (const core::Mesh& m : r->meshes) {
      if (m.normals.size() != m.positions.size()) std::abort();
      if (!m.uvs.empty() && m.uvs.size() != m.positions.size()) std::abort();
      for (uint32_t i : m.indices) {
        if (i >= m.positions.size()) std::abort();
      }
    }
  } else if (r.error().message.find('\n') != std::string::npos) {
    std::abort();  // an error is one line
  }
  return 0;
}
