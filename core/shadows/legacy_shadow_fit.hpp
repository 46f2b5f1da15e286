// legacy_shadow_fit.hpp: the one sun shadow map of the Wii-class path (no cascades), fitted by
// core to what the camera sees. Light space is a rotation that depends on the sun alone; the map
// covers the light-space box of the view frustum (out to max_distance) clipped to the scene's
// bounds, grown to a step of 1/8 of a power of two metres so its size holds still as the camera
// moves, and its origin snapped to whole texels so shadows do not swim. GL 1.4 has no depth
// clamp, so instead of pancaking the depth range spans every caster of the scene along the sun.
// The backend gets the matrix it renders the map with and the four eye-linear texgen planes
// that look it up (GL_EYE_PLANE, given with an identity modelview: eye-space planes), one set per
// PCF tap.
#pragma once

#include <array>
#include <vector>

#include <glm/glm.hpp>

#include "core/base/scene.hpp"

namespace twinlight::core {

struct LegacyShadowSettings {
  bool enabled = true;
  int resolution = 512;  // texels a side, a power of two (GL 1.4 textures); one tile at 640x480 is
                         // 512x480, so the map costs two scene draws
  // View depth covered (less when the camera's far is); 0: the scene's
  // settings.shadows.max_distance where it has one (set, or from its size), else 60 m.
  float max_distance = 0.0f;
  float polygon_offset_factor = 1.5f;  // glPolygonOffset while rendering the map (slope bias)
  float polygon_offset_units = 4.0f;
  // Percentage-closer filtering in one pass: the map is looked up on this many texture units
  // (1, 2 or 4; other counts round down to one of these), each a 2x2 filtered compare, offset by
  // (+-offset, +-offset) texels (2 taps: the diagonal pair), and the combiners average them.
  // 2 by measurement on llvmpipe (builtin:default 640x480, against modern's colour): 1 tap 1.90 %
  // of pixels off by more than 5/255, 2 taps 1.78 % for +0.5 ms, 4 taps 1.62 % for +5.9 ms.
  int pcf_taps = 2;
  float pcf_offset_texels = 1.0f;
  // The talk's contribution culling on the map, with its first cascade's threshold
  // (ShadowSettings::contribution_px[0], in kContributionLines-high pixels): a merged batch whose
  // largest member would span fewer pixels of the main view is not drawn into it. 0: off. Objects
  // with their own lists (the hero, moving objects, cookies) are always drawn.
  float contribution_px = 5.0f;
};

struct LegacyShadowPlan {
  bool enabled = false;
  int resolution = 512;
  glm::mat4 world_to_light{1.0f};   // world -> the map's clip space (ortho, GL z in [-1, 1])
  glm::mat4 view_to_texture{1.0f};  // eye space -> [0, 1]^3 map coordinates
  std::array<glm::vec4, 4> texgen_planes{};  // rows of view_to_texture: S, T, R, Q
  // One set of planes per PCF tap: texgen_planes with S and T moved by the tap's offset.
  std::vector<std::array<glm::vec4, 4>> tap_planes;
  float texel_world = 0.0f;                  // metres per texel
  float depth_range = 0.0f;                  // metres the map's depth spans
  float polygon_offset_factor = 1.5f, polygon_offset_units = 4.0f;
};

LegacyShadowPlan fit_legacy_shadow(const Scene& scene, const Camera& camera, float aspect,
                                   const glm::mat4& view, const LegacyShadowSettings& settings);

// The box of every object's bounds in light space, which the map's depth range spans: it depends
// on the objects and the sun's direction alone, so a caller may keep it while both stay the same.
struct LegacyShadowSceneBox {
  glm::vec3 min{1e30f}, max{-1e30f};
};
LegacyShadowSceneBox legacy_shadow_scene_box(const Scene& scene);
// Light space: a rotation that depends on the sun alone (-Z along the light's travel).
glm::mat4 legacy_shadow_light_basis(const glm::vec3& sun_from);
// One object's bounds in light space, as legacy_shadow_scene_box takes them.
inline Bounds legacy_shadow_object_box(const Scene& scene, const Object& o, const glm::mat4& light) {
  return transform_bounds(scene.meshes[o.mesh].bounds, light * o.world);
}
// The same fit, with the scene's box given (legacy_shadow_scene_box(scene)).
LegacyShadowPlan fit_legacy_shadow(const Scene& scene, const Camera& camera, float aspect,
                                   const glm::mat4& view, const LegacyShadowSettings& settings,
                                   const LegacyShadowSceneBox& scene_box);

}  // namespace twinlight::core
