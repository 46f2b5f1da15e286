#include "core/shadows/shadow_plan.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>

#include "core/base/closed_mesh.hpp"
#include "core/base/culling.hpp"
#include "core/base/draw_item.hpp"
#include "core/shadows/shadow_caster_cache.hpp"

namespace twinlight::core {
namespace {

// Texture coordinates from clip space: [-1, 1] -> [0, 1] on every axis.
glm::mat4 clip_to_texture() {
  glm::mat4 m(0.5f);
  m[3] = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
  return m;
}

uint64_t level_id(const Scene& scene) {
  uint64_t h = std::hash<std::string>{}(scene.source);
  h ^= scene.geometry_revision * 0x9E3779B97F4A7C15ull;
  h ^= uint64_t(scene.objects.size()) * 0xC2B2AE3D27D4EB4Full;
  h ^= uint64_t(reinterpret_cast<uintptr_t>(&scene));
  return h;
}

// Frustum and contribution culling of one cascade: the casters that stay, as scene objects.
// Contribution is the talk's: the main camera's test ("instead of clipping out if it was smaller
// than 1 pixel, we clip if it is smaller than 5, 15 and 25 pixels for each successive cascade"),
// the bounding sphere's diameter on screen, in pixels of the game's 720-line frame whatever this
// frame's size (kContributionLines). Counted in the cascade's texels instead, 15 and 25 texels
// at 512 were 10 and 25 m: whole houses of a town seen from above dropped out of cascades 2 and
// 3, and their shadows with them; counted in this frame's own pixels, a small frame dropped more.
std::vector<int> cull_cascade(const BoundsSoA& bounds, const CascadeFit& fit, float margin,
                              const glm::vec3& eye, float pixels_per_unit, float min_px,
                              ShadowCascadePlan& out) {
  // The near plane is dropped: casters between the sun and the cascade are pancaked, not culled.
  Frustum f = frustum_from_matrix(fit.view_projection, true);
  for (int p = 0; p < f.count; ++p) f.planes[p].w += margin;
  const size_t n = bounds.size();
  std::vector<uint8_t> keep(n, 1);
  cull_spheres(bounds, f, keep.data());
  const size_t in_frustum = cull_boxes(bounds, f, keep.data());
  const size_t big = cull_small_perspective(bounds, eye, pixels_per_unit, min_px, keep.data());
  out.removed_frustum = int(n - in_frustum);
  out.removed_contribution = int(in_frustum - big);
  std::vector<int> objects;
  objects.reserve(big);
  for (size_t i = 0; i < n; ++i) {
    if (keep[i]) objects.push_back(int(i));
  }
  return objects;
}

// A depth rounded to an eighth of its power of two, up or down.
float quantise_depth(float d, bool up) {
  const float step = std::exp2(std::floor(std::log2(d))) / 8.0f;
  return (up ? std::ceil(d / step) : std::floor(d / step)) * step;
}

// The view depths the cascades split: from the nearest object the main view keeps (its bounding
// sphere's near side, rounded down to an eighth of its power of two so that a moving camera keeps
// its splits), or the camera's near, to min(camera far, max_distance). A camera looking at a
// town from afar splits its cascades over the town, not over the empty air in front of it.
// (Fitting the far end to the objects too made builtin:default's 512 mask worse, 2.0 % against
// 1.1 % mean error: its cascades' borders moved onto the room.)
glm::vec2 cascade_depth_range(const BoundsSoA& b, const std::vector<uint8_t>& main_visible,
                              const glm::mat4& view, const Camera& camera, float max_distance) {
  const float far = std::min(camera.far, max_distance);
  const glm::vec4 row(view[0][2], view[1][2], view[2][2], view[3][2]);  // view-space z
  float lo = 1e30f;
  for (size_t i = 0; i < main_visible.size(); ++i) {
    if (!main_visible[i]) continue;
    lo = std::min(lo, -glm::dot(row, glm::vec4(b.cx[i], b.cy[i], b.cz[i], 1.0f)) - b.radius[i]);
  }
  const float near = lo > camera.near && lo < 1e30f ? quantise_depth(lo, false) : camera.near;
  return far > 2.0f * near ? glm::vec2(near, far) : glm::vec2(camera.near, far);
}

}  // namespace

ShadowPlan plan_shadows(const Scene& scene, const Camera& camera, float aspect,
                        const glm::mat4& view, const ShadowSettings& requested,
                        const std::vector<uint8_t>& main_visible, const BoundsSoA& bounds,
                        ShadowCasterCache* cache) {
  const auto t0 = std::chrono::steady_clock::now();
  ShadowPlan plan;
  const ShadowSettings s = resolve_shadow_settings(requested, scene.settings);
  plan.enabled = s.enabled;
  plan.resolution = s.resolution;
  plan.pancake = s.pancake;
  plan.filter = s.filter;
  const float sigma = std::max(s.pcf_sigma_texels, 0.1f);
  plan.pcf_weights = grid_pcf_weights(sigma);
  plan.pcf_taps = rotated_pcf_taps(sigma);
  plan.pcf_tile = pcf_rotation_tile();
  if (!s.enabled) return plan;

  const glm::vec2 range = cascade_depth_range(bounds, main_visible, view, camera, s.max_distance);
  const float pixels_per_unit =
      kContributionLines / (2.0f * std::tan(glm::radians(camera.fov_y_deg) * 0.5f));
  const std::vector<float> splits = practical_splits(range.x, range.y, s.cascades, s.split_lambda);
  const glm::mat4 inv_view = glm::inverse(view);
  const int draw_count = int(scene.objects.size());
  // Casters that may be drawn by their front faces alone: closed meshes, placed without a mirror
  // (which would turn their winding). Under the per-vertex clamp a face's depth is interpolated
  // from clamped corners, which need not keep the front face the nearer: both faces there.
  std::shared_ptr<const std::vector<uint8_t>> closed;
  if (s.solids_by_front_faces && s.pancake == Pancake::kDepthClamp)
    closed = cached_closed_meshes(scene);
  auto front_faces_suffice = [&](int o) {
    const Object& object = scene.objects[size_t(o)];
    return (*closed)[size_t(object.mesh)] && glm::determinant(glm::mat3(object.world)) > 0.0f;
  };
  std::vector<int> rest;  // a cascade's casters drawn by both faces, after the solids

  if (cache) {
    cache->begin_frame(level_id(scene), camera.position, s.cascades, s.alternate,
                       s.camera_cut_distance);
    if (cache->handles().size() != scene.objects.size()) {
      std::vector<ObjectHandle> h;
      h.reserve(scene.objects.size());
      for (size_t i = 0; i < scene.objects.size(); ++i) h.push_back(cache->table().create(int(i)));
      cache->set_handles(std::move(h));
    }
  }

  for (int c = 0; c < s.cascades; ++c) {
    const CascadeFit fit =
        fit_cascade(camera, aspect, scene.sun.from, splits[c], splits[c + 1], s.resolution);
    ShadowCascadePlan cp;
    cp.view_projection = fit.view_projection;
    cp.view_to_shadow = clip_to_texture() * fit.view_projection * inv_view;
    cp.near_split = fit.near_split;
    cp.far_split = fit.far_split;
    cp.texel_world = fit.texel_world;
    cp.radius = fit.radius;
    const float texel_depth = fit.texel_world / fit.depth_range;  // one texel, in depth units
    cp.bias_min = s.bias_min_texels * texel_depth;
    cp.bias_max = s.bias_max_texels * texel_depth;
    cp.static_bias = s.static_bias_texels * texel_depth;
    const float min_px = s.contribution_px[std::min<size_t>(c, s.contribution_px.size() - 1)];
    std::vector<int> objects;
    const bool due = !cache || cache->cull_due(c);
    if (due) {
      // A list that will be reused next frame is culled with a margin for the camera's motion.
      const bool reused = cache && s.alternate && c > 0;
      objects = cull_cascade(bounds, fit, reused ? s.alternation_margin : 0.0f, camera.position,
                             pixels_per_unit, min_px, cp);
      if (cache) {
        std::vector<ObjectHandle> handles;
        handles.reserve(objects.size());
        for (int o : objects) handles.push_back(cache->handles()[o]);
        cache->store(c, std::move(handles));
      }
    } else {
      objects = cache->cached(c, &cp.stale_handles);
      cp.culled_this_frame = false;
    }
    cp.casters.reserve(objects.size());
    rest.clear();
    for (int o : objects) {
      if (o >= draw_count) continue;
      (!closed || front_faces_suffice(o) ? cp.casters : rest).push_back(o);
    }
    cp.front_faces_only = closed ? int(cp.casters.size()) : 0;
    cp.casters.insert(cp.casters.end(), rest.begin(), rest.end());
    cp.drawn = int(cp.casters.size());
    if (!due) cp.removed_alternation = int(scene.objects.size()) - cp.drawn;
    plan.cascades.push_back(std::move(cp));
  }
  if (cache) cache->end_frame();
  plan.cull_ms =
      std::chrono::duration<float, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return plan;
}

}  // namespace twinlight::core
