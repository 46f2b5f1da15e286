#include "core/plan/batch_culling.hpp"

#include <cmath>
#include <utility>

namespace twinlight::core {
namespace {

// cull_small_perspective's test, with the largest member's radius `r` at the box's nearest point:
// whether a batch would span at least `min_px` pixels (`ppu`: pixels a unit at distance 1).
bool spans_enough(const Bounds& box, float r, const glm::vec3& eye, float ppu, float min_px) {
  const glm::vec3 near_point = glm::clamp(eye, box.min, box.max);
  const float d2 = glm::dot(near_point - eye, near_point - eye);
  const float k = 2.0f * ppu * r;
  return k * k >= min_px * min_px * d2 || d2 <= r * r;
}

}  // namespace

std::vector<int> depth_batches_in_clip(const StaticBatches& batches, const std::vector<int>& list,
                                       const glm::mat4& clip_from_world) {
  std::vector<uint8_t> keep(batches.depth_batches.size(), 1);
  cull_boxes(batches.depth_bounds, frustum_from_matrix(clip_from_world), keep.data());
  std::vector<int> out;
  for (int b : list)
    if (keep[size_t(b)]) out.push_back(b);
  return out;
}

LegacyBatchPlan plan_legacy_batches(const Scene& scene, std::shared_ptr<const StaticBatches> batches,
                                    const BatchView& view, const LegacyShadowPlan& sun) {
  LegacyBatchPlan p;
  p.batches = std::move(batches);
  const StaticBatches& s = *p.batches;
  const size_t n = s.batches.size();
  std::vector<uint8_t> keep(n, 1);
  const Frustum f = frustum_from_matrix(view.view_projection);
  cull_spheres(s.bounds, f, keep.data());
  const size_t in_frustum = cull_boxes(s.bounds, f, keep.data());
  const float ppu =
      float(view.height) / (2.0f * std::tan(glm::radians(view.camera->fov_y_deg) * 0.5f));
  size_t big = 0;
  const glm::vec3 eye = view.camera->position;
  for (size_t b = 0; b < n; ++b) {
    if (!keep[b]) continue;
    const StaticBatch& batch = s.batches[b];
    keep[b] = uint8_t(spans_enough(batch.geometry.bounds, batch.member_radius, eye, ppu, view.min_px));
    big += keep[b];
  }
  p.main_removed_frustum = int(n - in_frustum);
  p.main_removed_contribution = int(in_frustum - big);
  // The view is a rigid motion: its 3x3 is its own normal matrix.
  const glm::mat3 normal_view(view.view);
  p.main.reserve(big);
  for (size_t b = 0; b < n; ++b) {
    if (!keep[b]) continue;
    const StaticBatch& batch = s.batches[b];
    const Material& material = scene.materials.at(size_t(batch.material));
    DrawItem& d = p.main.emplace_back();
    d.object = -1;
    d.mesh = int(b);
    d.model_view = view.view;
    d.normal_view = normal_view;
    d.albedo = material.base_color;
    d.texture = batch.uvs ? material.base_color_texture : -1;
  }
  if (sun.enabled) {
    const size_t m = s.depth_batches.size();
    keep.assign(m, 1);
    cull_boxes(s.depth_bounds, frustum_from_matrix(sun.world_to_light), keep.data());
    // The talk's contribution rule, as the cascades apply it: a depth batch whose largest member,
    // at the batch box's nearest point, would span fewer main-view pixels than sun_min_px casts
    // nothing the map's texels would keep.
    for (size_t b = 0; b < m; ++b) {
      if (!keep[b]) continue;
      const DepthBatch& d = s.depth_batches[b];
      if (view.sun_min_px > 0.0f &&
          !spans_enough(d.geometry.bounds, d.member_radius, eye, ppu, view.sun_min_px)) {
        ++p.sun_map_removed_contribution;
        continue;
      }
      p.sun_map.push_back(int(b));
    }
  }
  return p;
}

}  // namespace twinlight::core
