// gltf_loader.hpp: glTF 2.0 (`.gltf` with external or data-URI buffers, `.glb`) to a Scene through
// tinygltf. tinygltf 2.7 parses but hardly validates (it takes out-of-range indices, accessors
// that overrun their buffers and node cycles), so this loader checks every index, accessor range
// and node link itself: a broken file is one error line `<file>: <problem>`, never a crash.
// Geometry is flattened: one Mesh per triangle primitive, one Object per node and primitive, placed
// by the node's world matrix; the camera frames the whole scene (frame_bounds).
#pragma once

#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "core/scene.hpp"

namespace core {

// The main file (`.gltf` or `.glb`) is refused above this size before it is read.
inline constexpr uint64_t kMaxGltfFileBytes = 1ull << 30;

Result<Scene> load_gltf(const std::string& path);

}  // namespace core
