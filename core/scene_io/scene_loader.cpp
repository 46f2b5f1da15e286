#include "core/scene_io/scene_loader.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>

#include "core/scene_io/builtin_scene.hpp"
#include "core/scene_io/gltf_loader.hpp"
#include "core/scene_io/scene_file.hpp"

namespace twinlight::core {
namespace {

constexpr std::string_view kBuiltinPrefix = "builtin:";

bool ends_with_ci(const std::string& s, std::string_view suffix) {
  if (s.size() < suffix.size()) return false;
  return std::equal(suffix.begin(), suffix.end(), s.end() - suffix.size(), [](char a, char b) {
    return std::tolower(static_cast<unsigned char>(a)) ==
           std::tolower(static_cast<unsigned char>(b));
  });
}

}  // namespace

void apply_default_lighting(Scene& scene) {
  const Scene lit = make_builtin_scene("default").value();
  if (!scene.sun_from_file) scene.sun = lit.sun;
  scene.light_rig = lit.light_rig;
  scene.dark_rig = lit.dark_rig;
  scene.settings = lit.settings;
}

void fit_settings_to_scene_size(Scene& scene, const Bounds& bounds, bool fit_radius,
                                bool fit_max_distance) {
  const float diagonal = glm::length(bounds.max - bounds.min);
  if (!(diagonal > 0.0f) || !std::isfinite(diagonal)) return;  // nothing drawn: keep the defaults
  RenderSettings& s = scene.settings;
  if (fit_radius) {
    s.ssao_radius = diagonal * kSsaoRadiusPerDiagonal;
    s.ssao_radius_from_size = true;
  }
  if (fit_max_distance) {
    s.shadow_max_distance = diagonal * kShadowReachPerDiagonal;
    s.shadow_max_distance_from_size = true;
  }
}

Result<Scene> load_scene(const std::string& spec) {
  return load_scene(spec, LoadOptions{});
}

Result<Scene> load_scene(const std::string& spec, const LoadOptions& options) {
  if (spec.rfind(kBuiltinPrefix, 0) == 0)
    return make_builtin_scene(spec.substr(kBuiltinPrefix.size()));
  if (ends_with_ci(spec, ".json")) return load_scene_file(spec, options);
  if (ends_with_ci(spec, ".gltf") || ends_with_ci(spec, ".glb")) {
    auto scene = load_gltf(spec, options);
    if (scene) {
      apply_default_lighting(*scene);
      fit_settings_to_scene_size(*scene, scene_bounds(*scene), true, true);
    }
    return scene;
  }
  return bad_input(spec +
                   ": unknown kind of scene; expected builtin:NAME, a .json scene file, "
                   "a .gltf or a .glb");
}

Bounds scene_bounds(const Scene& scene) {
  Bounds b{glm::vec3(INFINITY), glm::vec3(-INFINITY)};
  bool any = false;
  for (const Object& o : scene.objects) {
    const Mesh& mesh = scene.meshes[o.mesh];
    if (mesh.positions.empty()) continue;
    const Bounds w = transform_bounds(mesh.bounds, o.world);
    b.min = glm::min(b.min, w.min);
    b.max = glm::max(b.max, w.max);
    any = true;
  }
  return any ? b : Bounds{};
}

// The bounding sphere of `b` fills the vertical field of view less a 10% margin; near and far
// bracket the sphere with room to spare (far / near stays below ~100 for any fov).
Camera frame_bounds(const Bounds& b, float fov_y_deg) {
  const float fov = std::clamp(fov_y_deg, 1.0f, 179.0f);
  // Any size frames the same way (a millimetre model as a kilometre one); a single point gets 1 mm.
  float radius = 0.5f * glm::length(b.max - b.min);
  if (!(radius > 0.0f)) radius = 1e-3f;
  const float dist = 1.1f * radius / std::sin(glm::radians(0.5f * fov));
  Camera cam;
  cam.target = b.center();
  cam.position = cam.target + glm::normalize(glm::vec3(0.6f, 0.45f, 1.0f)) * dist;
  cam.up = glm::vec3(0.0f, 1.0f, 0.0f);
  cam.fov_y_deg = fov;
  cam.near = 0.5f * (dist - radius);
  cam.far = 2.0f * (dist + radius);
  return cam;
}

}  // namespace twinlight::core
