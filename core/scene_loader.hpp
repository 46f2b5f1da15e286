// scene_loader.hpp: one entry point from a user's --scene argument to a Scene.
// `builtin:NAME`, `*.scene.json` (or any .json), `*.gltf`, `*.glb`.
#pragma once

#include <string>

#include "core/error.hpp"
#include "core/scene.hpp"

namespace core {

Result<Scene> load_scene(const std::string& spec);

// A camera that frames `b` from the front-right and above, for glTF files without a scene file.
Camera frame_bounds(const Bounds& b, float fov_y_deg = 60.0f);
Bounds scene_bounds(const Scene& scene);
// A glTF carries no rigs: one loaded from a file (alone or under a scene file) is lit as
// builtin:default is (sun, both rigs, exposure) until a scene file says otherwise.
void apply_default_lighting(Scene& scene);

}  // namespace core
