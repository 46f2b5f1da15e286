#include "core/scene_io/glb_container.hpp"

#include <cstdint>
#include <cstring>
#include <string>

namespace twinlight::core {
namespace {

constexpr uint32_t kJson = 0x4E4F534A;  // "JSON"
constexpr uint32_t kBin = 0x004E4942;   // "BIN\0"

uint32_t u32_at(std::string_view b, size_t offset) {
  uint32_t v;
  std::memcpy(&v, b.data() + offset, 4);  // GLB is little-endian, as is every target here
  return v;
}

std::string str(uint64_t n) {
  return std::to_string(n);
}

}  // namespace

bool has_glb_magic(std::string_view bytes) {
  return bytes.size() >= 4 && bytes.substr(0, 4) == "glTF";
}

Result<GlbChunks> split_glb(std::string_view bytes) {
  if (!has_glb_magic(bytes))
    return bad_input("not a binary glTF: the file does not start with 'glTF'");
  if (bytes.size() < 12) {
    return bad_input("GLB header is cut short: " + str(bytes.size()) + " of 12 bytes");
  }
  const uint32_t version = u32_at(bytes, 4);
  if (version != 2) return bad_input("GLB version is " + str(version) + ", expected 2");
  const uint32_t length = u32_at(bytes, 8);
  if (length != bytes.size()) {
    return bad_input("GLB header declares " + str(length) + " bytes, the file has " +
                     str(bytes.size()));
  }
  GlbChunks out;
  bool have_json = false;
  size_t at = 12;
  for (int index = 0; at < bytes.size(); ++index) {
    if (bytes.size() - at < 8) {
      return bad_input("GLB chunk " + str(index) + " header is cut short at byte " + str(at));
    }
    const uint32_t chunk_length = u32_at(bytes, at);
    const uint32_t type = u32_at(bytes, at + 4);
    at += 8;
    if (chunk_length > bytes.size() - at) {
      return bad_input("GLB chunk " + str(index) + " of " + str(chunk_length) +
                       " bytes overruns the file (" + str(bytes.size() - at) + " bytes left)");
    }
    if (chunk_length % 4 != 0) {
      return bad_input("GLB chunk " + str(index) + " length " + str(chunk_length) +
                       " is not a multiple of 4");
    }
    std::string_view data = bytes.substr(at, chunk_length);
    at += chunk_length;
    if (index == 0 && type != kJson) return bad_input("GLB's first chunk is not JSON");
    if (type == kJson) {
      if (have_json) return bad_input("GLB has a second JSON chunk");
      if (chunk_length == 0) return bad_input("GLB JSON chunk is empty");
      have_json = true;
      out.json = data;
    } else if (type == kBin) {
      if (out.bin) return bad_input("GLB has a second BIN chunk");
      if (index != 1) return bad_input("GLB BIN chunk is chunk " + str(index) + ", not chunk 1");
      if (chunk_length == 0) return bad_input("GLB BIN chunk is empty");
      out.bin = data;
    }
    // Chunks of other types are skipped, as the specification asks.
  }
  if (!have_json) return bad_input("GLB has no JSON chunk");
  return out;
}

}  // namespace twinlight::core
