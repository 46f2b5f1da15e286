#include "core/shadows/legacy_shadow_fit.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "core/shadows/drop_shadow.hpp"

namespace twinlight::core {
namespace {

struct Box3 {
  glm::vec3 min{1e30f}, max{-1e30f};
  void add(const glm::vec3& p) { min = glm::min(min, p), max = glm::max(max, p); }
};

// Rotation only: -Z along the light's travel, a fixed up so the basis depends on the sun alone.
glm::mat4 light_basis(const glm::vec3& sun_from) {
  const glm::vec3 f = -glm::normalize(sun_from);
  const glm::vec3 up = std::abs(f.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
  return glm::lookAt(glm::vec3(0.0f), f, up);
}

Box3 frustum_box(const Camera& camera, float aspect, const glm::mat4& view_to_light, float far) {
  Box3 b;
  const float ty = std::tan(glm::radians(camera.fov_y_deg) * 0.5f), tx = ty * aspect;
  for (float d : {camera.near, far}) {
    for (int i = 0; i < 4; ++i) {
      const glm::vec3 v((i & 1 ? 1 : -1) * tx * d, (i & 2 ? 1 : -1) * ty * d, -d);
      b.add(glm::vec3(view_to_light * glm::vec4(v, 1.0f)));
    }
  }
  return b;
}

}  // namespace

glm::mat4 legacy_shadow_light_basis(const glm::vec3& sun_from) {
  return light_basis(sun_from);
}

LegacyShadowSceneBox legacy_shadow_scene_box(const Scene& scene) {
  const glm::mat4 light = light_basis(scene.sun.from);
  Box3 b;
  for (const Object& o : scene.objects) {
    const Bounds lb = legacy_shadow_object_box(scene, o, light);
    b.add(lb.min);
    b.add(lb.max);
  }
  return {b.min, b.max};
}

LegacyShadowPlan fit_legacy_shadow(const Scene& scene, const Camera& camera, float aspect,
                                   const glm::mat4& view, const LegacyShadowSettings& settings) {
  const bool enabled = settings.enabled && !scene.objects.empty();
  return fit_legacy_shadow(scene, camera, aspect, view, settings,
                           enabled ? legacy_shadow_scene_box(scene) : LegacyShadowSceneBox{});
}

LegacyShadowPlan fit_legacy_shadow(const Scene& scene, const Camera& camera, float aspect,
                                   const glm::mat4& view, const LegacyShadowSettings& settings,
                                   const LegacyShadowSceneBox& scene_box) {
  LegacyShadowPlan p;
  p.enabled = settings.enabled && !scene.objects.empty();
  p.resolution = settings.resolution;
  p.polygon_offset_factor = settings.polygon_offset_factor;
  p.polygon_offset_units = settings.polygon_offset_units;
  if (!p.enabled) return p;
  const glm::mat4 light = light_basis(scene.sun.from);
  Box3 all;
  all.min = scene_box.min;
  all.max = scene_box.max;
  const float reach = settings.max_distance > 0.0f              ? settings.max_distance
                      : scene.settings.shadow_max_distance > 0.0f ? scene.settings.shadow_max_distance
                                                                  : 60.0f;
  const Box3 seen =
      frustum_box(camera, aspect, light * glm::inverse(view), std::min(camera.far, reach));
  glm::vec2 lo = glm::max(glm::vec2(all.min), glm::vec2(seen.min));
  glm::vec2 hi = glm::min(glm::vec2(all.max), glm::vec2(seen.max));
  if (lo.x >= hi.x || lo.y >= hi.y) lo = glm::vec2(all.min), hi = glm::vec2(all.max);
  // A square map, its side grown to a step of 1/8 of the next power of two (stable size).
  const float span = std::max(hi.x - lo.x, hi.y - lo.y) * 1.02f;
  const float step = std::exp2(std::ceil(std::log2(span))) / 8.0f;
  const float side = std::ceil(span / step) * step;
  p.texel_world = side / float(p.resolution);
  const glm::vec2 centre = glm::floor(0.5f * (lo + hi) / p.texel_world) * p.texel_world;
  // Room beyond the casters along the sun, in proportion to their depth so any size fits alike.
  const float pad = 0.02f * (all.max.z - all.min.z);
  const float near = -all.max.z - pad, far = -all.min.z + pad;
  p.depth_range = far - near;
  const float h = 0.5f * side;
  p.world_to_light =
      glm::ortho(centre.x - h, centre.x + h, centre.y - h, centre.y + h, near, far) * light;
  p.view_to_texture = texture_bias() * p.world_to_light * glm::inverse(view);
  p.texgen_planes = matrix_rows(p.view_to_texture);
  // s' = s + dx q moves the lookup by dx in map coordinates after the projective divide.
  const float d = settings.pcf_offset_texels / float(p.resolution);
  const glm::vec2 offsets[4] = {{-d, -d}, {d, d}, {d, -d}, {-d, d}};
  const int taps = settings.pcf_taps >= 4 ? 4 : settings.pcf_taps >= 2 ? 2 : 1;
  for (int k = 0; k < taps; ++k) {
    const glm::vec2 o = taps == 1 ? glm::vec2(0.0f) : offsets[k];  // 2 taps: the diagonal
    std::array<glm::vec4, 4> planes = p.texgen_planes;
    planes[0] += o.x * planes[3];
    planes[1] += o.y * planes[3];
    p.tap_planes.push_back(planes);
  }
  return p;
}

}  // namespace twinlight::core
