// gltf_loader.hpp: glTF 2.0 (`.gltf` with external or data-URI buffers, `.glb`) to a Scene.
// Parsing, the URI policy and every bounds check are in core/scene_io/gltf_parse.hpp and
// core/scene_io/gltf_accessors.hpp: a broken file is one error line `<file>: <problem>`, never a crash, and
// a file whose buffer views or accessors point outside its data is refused as a whole.
// Geometry is flattened: one Mesh per triangle primitive (POSITION, NORMAL or flat normals,
// TEXCOORD_0 in glTF's convention, (0, 0) the image's top-left), one Object per node and primitive,
// placed by the node's world matrix. Materials keep the base colour factor and texture (decoded,
// capped: core/scene_io/texture_decode.hpp). The first KHR_lights_punctual directional light is the sun;
// perspective cameras land in Scene::cameras by name; skins, animations and other lights are left
// out with a line in Scene::notes. The scene's camera frames the whole scene (frame_bounds).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/base/error.hpp"
#include "core/base/scene.hpp"
#include "core/scene_io/scene_loader.hpp"

namespace twinlight::core {

// The main file (`.gltf` or `.glb`) is refused above this size (or the memory cap) before it is
// read.
inline constexpr uint64_t kMaxGltfFileBytes = 1ull << 30;

Result<Scene> load_gltf(const std::string& path);
Result<Scene> load_gltf(const std::string& path, const LoadOptions& options);
// The same from bytes already in memory (the fuzzer's entry): `path` names the file in messages
// and decides nothing else (a GLB is known by its magic); external URIs resolve from `model_dir`.
Result<Scene> load_gltf_from_memory(std::string_view bytes, const std::string& path,
                                    const std::string& model_dir, const LoadOptions& options);

}  // namespace twinlight::core
