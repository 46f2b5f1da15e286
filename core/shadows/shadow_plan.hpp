// shadow_plan.hpp: what the modern shadow passes need for a frame, planned in core: per cascade
// the light's view-projection (core/shadows/cascades.hpp: stable fit, pancaked), the matrix from view
// space to shadow-map coordinates, the split depths, the texel size and the bias limits in the
// map's depth units, and the caster list (indices into FramePlan::draws) after frustum,
// contribution and alternation culling (core/base/culling.hpp, core/shadows/shadow_caster_cache.hpp), with
// the counts of each.
//
// Accounting: every scene object lands in exactly one bucket per cascade each frame: drawn, or
// removed by the frustum, by contribution, or by alternation. A cascade culled this frame has
// nothing removed by alternation; a cascade reusing last frame's list tested nothing this frame,
// so every object not drawn from the cached list (including cached handles that went stale) is
// counted as removed by alternation.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/base/draw_item.hpp"
#include "core/shadows/cascades.hpp"
#include "core/base/scene.hpp"

namespace twinlight::core {

class ShadowCasterCache;

struct ShadowCascadePlan {
  glm::mat4 view_projection{1.0f};  // world -> cascade clip space (GL ortho)
  glm::mat4 view_to_shadow{1.0f};   // view space -> map coordinates: u, v, depth in [0, 1]
  float near_split = 0.0f, far_split = 0.0f;  // view depths (metres along -Z)
  float texel_world = 0.0f;                   // metres
  float radius = 0.0f;
  // In the map's depth units ([0, 1] over the cascade's depth range): the clamp of the dynamic
  // receiver-plane bias, and the static bias used where a pixel quad straddles two cascades.
  float bias_min = 0.0f, bias_max = 0.0f, static_bias = 0.0f;
  std::vector<int> casters;  // indices into FramePlan::draws
  // The first front_faces_only casters bound solids (core/base/closed_mesh.hpp), placed without a
  // mirror: drawn with their back faces culled, the same depth for half the triangles. The rest,
  // open meshes among them, cast with both faces.
  int front_faces_only = 0;
  bool culled_this_frame = true;
  int drawn = 0, removed_frustum = 0, removed_contribution = 0, removed_alternation = 0;
  int stale_handles = 0;  // cached handles that no longer validated (deleted objects)
};

struct ShadowPlan {
  bool enabled = false;
  int resolution = 512;
  Pancake pancake = Pancake::kDepthClamp;
  std::vector<ShadowCascadePlan> cascades;
  // The mask's filter (core/shadows/pcf_pattern.hpp). kGrid: taps at -1.5, -0.5, 0.5, 1.5 texels
  // on each axis, each a hardware 2x2 compare, weighted by a Gaussian
  // (ShadowSettings::pcf_sigma_texels, 0.75) separable in u and v, normalised. kRotated: the
  // offsets `pcf_taps` in texels, equally weighted, rotated per pixel by `pcf_tile`.
  ShadowFilter filter = ShadowFilter::kRotated;
  std::array<float, 4> pcf_weights{};
  std::array<glm::vec2, kRotatedPcfTaps> pcf_taps{};
  std::array<float, kPcfTileSize * kPcfTileSize> pcf_tile{};
  float cull_ms = 0.0f;  // CPU time planning the shadows (fit + culling)
};

struct BoundsSoA;

// Plans the shadows of a frame. `cache` may be null: then every cascade is culled every frame.
// `bounds`: the objects' world bounds (core/base/culling.hpp object_bounds), computed once a frame.
// The frame has one draw per scene object, in order (plan_frame's draws), so a caster's draw index
// is its object index; `main_visible[i]` says whether the main view keeps object i.
ShadowPlan plan_shadows(const Scene& scene, const Camera& camera, float aspect,
                        const glm::mat4& view, const ShadowSettings& settings,
                        const std::vector<uint8_t>& main_visible, const BoundsSoA& bounds,
                        ShadowCasterCache* cache);

}  // namespace twinlight::core
