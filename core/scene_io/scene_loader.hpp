// scene_loader.hpp: one entry point from a user's --scene argument to a Scene.
// `builtin:NAME`, `*.scene.json` (or any .json), `*.gltf`, `*.glb`.
#pragma once

#include <cstdint>
#include <string>

#include "core/base/error.hpp"
#include "core/base/scene.hpp"

namespace twinlight::core {

// What a loader may read. A glTF's external URIs (buffers, images) resolve only inside its own
// folder unless `allow_outside_files` (the CLI's --allow-outside-files); the file and its buffers
// together may not exceed `memory_cap_bytes`, checked before anything is allocated.
struct LoadOptions {
  bool allow_outside_files = false;
  uint64_t memory_cap_bytes = 1ull << 30;
};

Result<Scene> load_scene(const std::string& spec);
Result<Scene> load_scene(const std::string& spec, const LoadOptions& options);

// A camera that frames `b` from the front-right and above, for glTF files without a scene file.
Camera frame_bounds(const Bounds& b, float fov_y_deg = 60.0f);
Bounds scene_bounds(const Scene& scene);
// A glTF carries no rigs: one loaded from a file (alone or under a scene file) is lit as
// builtin:default is (both rigs, exposure, and the sun unless the glTF had a directional light)
// until a scene file says otherwise.
void apply_default_lighting(Scene& scene);

// A model's units are its author's: millimetres, metres or kilometres. Where a file leaves
// settings.ssao.radius or settings.shadows.max_distance unset, they follow the diagonal of `bounds`
// (the model's, before any floor) in builtin:default's own proportions: its 0.5 m and 80 m over
// its bounds' diagonal of sqrt(825) m (20 x 5 x 20).
inline constexpr float kDefaultSceneDiagonal = 28.7228f;
inline constexpr float kSsaoRadiusPerDiagonal = 0.5f / kDefaultSceneDiagonal;
inline constexpr float kShadowReachPerDiagonal = 80.0f / kDefaultSceneDiagonal;
void fit_settings_to_scene_size(Scene& scene, const Bounds& bounds, bool fit_radius,
                                bool fit_max_distance);

}  // namespace twinlight::core
