// scene_file.hpp: reads a `*.scene.json` (docs/scene-file.md) into a Scene. The glTF or
// builtin scene it names is loaded first, then the file's camera, sun, rigs and settings replace
// what that scene had. Reading is strict: an unknown key, a wrong type, a wrong array length, a
// duplicate key, a number that is not finite or out of range is an error that names the file and
// the key path (`scene.json: rigs.light.axes.+q: unknown key ...`), never a silent default.
#pragma once

#include <cstdint>
#include <string>

#include "core/base/error.hpp"
#include "core/base/scene.hpp"
#include "core/scene_io/scene_loader.hpp"

namespace twinlight::core {

// Input files larger than this are refused before they are read.
inline constexpr uint64_t kMaxSceneFileBytes = 64ull << 20;

Result<Scene> load_scene_file(const std::string& path);
Result<Scene> load_scene_file(const std::string& path, const LoadOptions& options);

// `text` is the file's contents; `path_for_messages` starts every error message; a relative
// `gltf` path is taken from `base_dir`; `options` are passed to the glTF loader.
Result<Scene> parse_scene_json(const std::string& text, const std::string& path_for_messages,
                               const std::string& base_dir);
Result<Scene> parse_scene_json(const std::string& text, const std::string& path_for_messages,
                               const std::string& base_dir, const LoadOptions& options);

}  // namespace twinlight::core
