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

namespace {

// A builtin town of many blocks is valid input that takes up to a second to build (116k objects
// at 4,000 blocks): once the fuzzer finds one, most of its executions go there and the run
// crawls. The town's own tests cover its size; here it stays at most kMaxFuzzTownBlocks.
constexpr long kMaxFuzzTownBlocks = 64;

bool names_a_large_town(const std::string& text) {
  for (size_t at = text.find("blocks="); at != std::string::npos; at = text.find("blocks=", at + 1)) {
    long n = 0;
    for (size_t i = at + 7; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i) {
      n = 10 * n + (text[i] - '0');
      if (n > kMaxFuzzTownBlocks) return true;
    }
  }
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (names_a_large_town(text)) return 0;
  core::LoadOptions options;
  options.memory_cap_bytes = 256ull << 20;
  core::Result<core::Scene> r =
      core::parse_scene_json(text, "fuzz.scene.json", g_base_dir, options);
  if (!r.ok() && r.error().message.find('\n') != std::string::npos) std::abort();
  if (r.ok() && !(r->camera.far > r->camera.near)) std::abort();
  return 0;
}
