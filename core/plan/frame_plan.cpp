#include "core/plan/frame_plan.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>

#include "core/base/culling.hpp"
#include "core/plan/matrix_lanes.hpp"
#include "core/plan/plan_cache.hpp"
#include "core/sh/rig.hpp"
#include "core/base/view.hpp"
#include "core/sh/volume.hpp"

namespace twinlight::core {
namespace {

using namespace matrix_lanes;  // Lanes, lanes, to_vec4, mul, inverse_transpose

// Main-camera culling (frustum, then contribution) over the objects' bounds: keep[i] says
// whether object i stays in the main view.
MainCulling cull_main(const BoundsSoA& b, const Camera& camera, const glm::mat4& view_projection,
                      int height, float min_px, std::vector<uint8_t>& keep) {
  keep.assign(b.size(), 1);
  const Frustum f = frustum_from_matrix(view_projection);
  cull_spheres(b, f, keep.data());
  const size_t in_frustum = cull_boxes(b, f, keep.data());
  const float ppu = float(height) / (2.0f * std::tan(glm::radians(camera.fov_y_deg) * 0.5f));
  const size_t big = cull_small_perspective(b, camera.position, ppu, min_px, keep.data());
  MainCulling m;
  m.drawn = int(big);
  m.removed_frustum = int(b.size() - in_frustum);
  m.removed_contribution = int(in_frustum - big);
  return m;
}

// Every object's draw, each written once while it is in cache (a DrawItem is large and there is
// one per object every frame). Only a draw that stays in the main view gets its view-space
// matrices and its occlusion-query box: the main view's passes alone read them.
std::vector<DrawItem> plan_draws(const Scene& scene, const BoundsSoA& b,
                                 const std::vector<uint8_t>& keep, const glm::mat4& view,
                                 const Camera& camera, float aspect, int* occluders) {
  std::vector<DrawItem> draws;
  draws.reserve(scene.objects.size());
  // A box farther than this from the camera (on some axis) is entered by every view ray in front
  // of the near plane: a ray at angle a off the axis reaches depth dist * cos(a), and cos(a) is
  // at least 1 / |near-plane corner direction| inside the frustum. Twice that, for safety.
  const float ty = std::tan(glm::radians(camera.fov_y_deg) * 0.5f), tx = ty * aspect;
  const float reach = 2.0f * camera.near * std::sqrt(1.0f + tx * tx + ty * ty);
  // Per mesh, once: whether it has texture coordinates (a few meshes, many objects).
  std::vector<uint8_t> has_uvs(scene.meshes.size());
  for (size_t m = 0; m < scene.meshes.size(); ++m) has_uvs[m] = !scene.meshes[m].uvs.empty();
  // And the least world-box area (m^2) that makes an object of the mesh an occluder.
  std::vector<float> occluder_area(scene.meshes.size());
  for (size_t m = 0; m < scene.meshes.size(); ++m)
    occluder_area[m] = float(scene.meshes[m].indices.size() / 3) / kOccluderTrianglesPerM2;
  const Lanes v[4] = {lanes(view[0]), lanes(view[1]), lanes(view[2]), lanes(view[3])};
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& o = scene.objects[i];
    DrawItem& d = draws.emplace_back(DrawItem::Unset{});
    d.object = static_cast<int>(i);
    d.mesh = o.mesh;
    d.model = o.world;
    const Material& material = scene.materials.at(o.material);
    d.albedo = material.base_color;
    d.texture = material.base_color_texture;
    d.shadow_cookie = o.shadow_cookie;
    // A texture without coordinates cannot be sampled: the factor alone is the albedo.
    if (!has_uvs.at(o.mesh)) d.texture = -1;
    d.main_visible = keep[i] != 0;
    if (!d.main_visible) {
      d.model_view = d.query_box_view = glm::mat4(1.0f);
      d.normal_view = glm::mat3(1.0f);
      continue;
    }
    Lanes mv[4];
    mul(v, d.model, mv);  // view * model
    d.model_view = glm::mat4(to_vec4(mv[0]), to_vec4(mv[1]), to_vec4(mv[2]), to_vec4(mv[3]));
    d.normal_view = inverse_transpose(mv);
    const glm::vec3 lo(b.min_x[i], b.min_y[i], b.min_z[i]), hi(b.max_x[i], b.max_y[i], b.max_z[i]);
    const glm::vec3 half = 0.505f * (hi - lo) + glm::vec3(0.01f);
    const glm::vec3 mid = 0.5f * (lo + hi);
    d.occluder = b.area[i] >= occluder_area[size_t(o.mesh)];
    *occluders += d.occluder;
    // Not queried when the camera is within the box grown by `reach`: the near plane could cut
    // the box's front faces away, and such a draw is simply drawn.
    d.query = glm::any(glm::greaterThan(glm::abs(camera.position - mid) - half, glm::vec3(reach)));
    // view * translate(mid) * scale(half), column by column.
    d.query_box_view = glm::mat4(to_vec4(v[0] * half.x), to_vec4(v[1] * half.y),
                                 to_vec4(v[2] * half.z), mul(v, glm::vec4(mid, 1.0f)));
  }
  return draws;
}

bool overlaps(const Bounds& a, const Bounds& b) {
  return glm::all(glm::lessThanEqual(a.min, b.max)) && glm::all(glm::lessThanEqual(b.min, a.max));
}

// The blend at every vertex of every draw that a volume's proxy touches (legacy path). A draw's
// world box is its object's (`b`: the world bounds, one per object and draw).
VertexBlends plan_vertex_blend(const Scene& scene, const std::vector<DrawItem>& draws,
                               const BoundsSoA& b) {
  VertexBlends out;
  out.reset(draws.size());
  if (scene.volumes.empty()) return out;
  std::vector<Bounds> proxies;
  std::vector<glm::mat4> to_volume;
  for (const Volume& v : scene.volumes) {
    proxies.push_back(
        transform_bounds({glm::vec3(-1.0f), glm::vec3(1.0f)}, volume_proxy_to_world(v)));
    to_volume.push_back(glm::inverse(volume_to_world(v)));
  }
  std::vector<int> touching;
  std::vector<glm::mat4> mesh_to_volume;
  for (size_t d = 0; d < draws.size(); ++d) {
    const Mesh& mesh = scene.meshes[draws[d].mesh];
    const Bounds wb{{b.min_x[d], b.min_y[d], b.min_z[d]}, {b.max_x[d], b.max_y[d], b.max_z[d]}};
    // volumes_blend, over the volumes whose proxy the draw's box meets (elsewhere a volume's
    // blend is 0), each with its mesh-to-volume matrix hoisted out of the vertex loop.
    touching.clear();
    mesh_to_volume.clear();
    for (size_t k = 0; k < proxies.size(); ++k) {
      if (!overlaps(wb, proxies[k])) continue;
      touching.push_back(int(k));
      mesh_to_volume.push_back(to_volume[k] * draws[d].model);
    }
    if (touching.empty()) continue;
    std::vector<float>& blend = out.add(d);
    blend.resize(mesh.positions.size());
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
      const glm::vec4 p(mesh.positions[i], 1.0f);
      float keep = 1.0f;
      for (size_t t = 0; t < touching.size(); ++t) {
        const Volume& v = scene.volumes[touching[t]];
        const float r = volume_radius_unit(v, glm::vec3(mesh_to_volume[t] * p));
        keep *= 1.0f - volume_falloff(r, v.falloff_start);
      }
      blend[i] = 1.0f - keep;
    }
  }
  return out;
}

std::vector<PlannedVolume> plan_volumes(const Scene& scene, const glm::mat4& view) {
  std::vector<PlannedVolume> out;
  const glm::mat4 inv_view = glm::inverse(view);
  for (const Volume& v : scene.volumes) {
    PlannedVolume p;
    p.shape = v.shape == Volume::Shape::kBox ? 1 : 0;
    p.proxy_model_view = view * volume_proxy_to_world(v);
    p.view_to_volume = glm::inverse(volume_to_world(v)) * inv_view;
    p.falloff_start = v.falloff_start;
    out.push_back(p);
  }
  return out;
}

// The plan; `cache` (may be null) keeps what it can from frame to frame, `shadow_cache` (may be
// null) the cascades' alternation.
FramePlan plan(const Scene& scene, const Camera& camera, const PlanSettings& settings,
               ShadowCasterCache* shadow_cache, PlanCache* cache) {
  FramePlan p;
  p.width = settings.width;
  p.height = settings.height;
  p.view = view_matrix(camera);
  p.projection = projection_matrix(camera, float(settings.width) / float(settings.height));
  p.view_projection = p.projection * p.view;
  p.inverse_projection = glm::inverse(p.projection);
  p.near = camera.near;
  p.far = camera.far;
  p.exposure = scene.settings.exposure;

  // The talk's per-frame step: the rig's lights move into view space and are projected again.
  const glm::mat3 to_view(p.view);
  p.light_sh_view = rig_to_sh(scene.light_rig, to_view);
  if (settings.light_blend.target) {
    p.light_sh_view = sh_blend(p.light_sh_view, rig_to_sh(*settings.light_blend.target, to_view),
                               settings.light_blend.t);
  }
  p.dark_sh_view = sh_truncate4(rig_to_sh(scene.dark_rig, to_view));
  p.light_poly_view = sh_polynomial(p.light_sh_view);
  p.dark_poly_view = sh_polynomial(p.dark_sh_view);

  p.sun_dir_view = glm::normalize(to_view * scene.sun.from);
  p.sun_radiance = scene.sun.color * scene.sun.intensity;

  const bool legacy = settings.target != PlanTarget::kModern;
  const bool modern = settings.target != PlanTarget::kLegacy;
  p.color_lut_gain = 0.5f * p.exposure;
  if (legacy) {
    const Sh9 dark = sh_pad9(p.dark_sh_view);
    const int size = settings.sphere_lut_size;
    SphereLutSet t = cache ? cache->tables.sphere_luts(p.light_sh_view, dark, size, p.color_lut_gain)
                           : bake_sphere_lut_set(p.light_sh_view, dark, size, p.color_lut_gain);
    p.ambient_lut_aov = std::move(t.light_range);
    p.dark_lut_aov = std::move(t.dark_range);
    p.ambient_lut_color = std::move(t.light_gain);
    p.dark_lut_color = std::move(t.dark_gain);
  }
  const float sun_max = std::max({p.sun_radiance.r, p.sun_radiance.g, p.sun_radiance.b});
  p.direct_aov_gain = sun_max > 0.0f ? 1.0f / sun_max : 1.0f;
  if (legacy) {
    p.sun_combiner_scale = sun_combiner_scale(p.sun_radiance, p.exposure);
    const float color_gain = p.exposure / float(p.sun_combiner_scale);
    const int size = settings.sun_cube_size;
    if (cache) {
      const std::array<SunCube, 2>& cubes = cache->tables.sun_cubes(
          p.sun_dir_view, p.sun_radiance, color_gain, p.direct_aov_gain, size);
      p.sun_cube_color = cubes[0];
      p.sun_cube_aov = cubes[1];
    } else {
      p.sun_cube_color = bake_sun_cube(p.sun_dir_view, p.sun_radiance, color_gain, size);
      p.sun_cube_aov = bake_sun_cube(p.sun_dir_view, p.sun_radiance, p.direct_aov_gain, size);
    }
  }

  BoundsSoA fresh;
  const BoundsSoA& bounds = cache ? cache->bounds.update(scene) : (fresh = object_bounds(scene));
  std::vector<uint8_t> keep;
  p.main_culling = cull_main(bounds, camera, p.view_projection, settings.height,
                             settings.main_contribution_px, keep);
  p.draws = plan_draws(scene, bounds, keep, p.view, camera,
                       float(settings.width) / float(settings.height), &p.main_culling.occluders);
  p.occlusion = settings.occlusion;
  if (p.occlusion == Occlusion::kAuto) {
    const bool many = p.main_culling.drawn >= kAutoOcclusionDraws;
    p.occlusion = !many                                          ? Occlusion::kOff
                  : settings.submission == Submission::kMultiDraw ? Occlusion::kHiZ
                                                                  : Occlusion::kQueries;
  }
  p.submission = settings.submission;
  p.target = settings.target;
  const float aspect = float(settings.width) / float(settings.height);
  if (modern) {
    p.ssao = plan_ssao(settings.ssao, settings.ssao_reference, scene.settings.ssao_radius,
                       p.projection, settings.height);
    p.shadows = plan_shadows(scene, camera, aspect, p.view, settings.shadows, keep, bounds,
                             shadow_cache);
  }
  if (legacy) {
    const bool fit = settings.legacy_shadow.enabled && !scene.objects.empty();
    if (cache && fit) {
      p.legacy_shadow = fit_legacy_shadow(scene, camera, aspect, p.view, settings.legacy_shadow,
                                          cache->legacy_scene_box.update(scene, cache->bounds));
    } else {
      p.legacy_shadow = fit_legacy_shadow(scene, camera, aspect, p.view, settings.legacy_shadow);
    }
    if (settings.legacy_batches.enabled) {
      const float sun_min_px = settings.legacy_shadow.contribution_px * float(settings.height) /
                               kContributionLines;
      const BatchView bv{&camera, p.view, p.view_projection, settings.height,
                         settings.main_contribution_px, sun_min_px};
      auto batches = cache ? cache->batches.get(scene, settings.legacy_batches, cache->bounds.version())
                           : cached_static_batches(scene, settings.legacy_batches);
      p.legacy_batches = plan_legacy_batches(scene, std::move(batches), bv, p.legacy_shadow);
    }
  }
  if (settings.drop_shadow) {
    p.drop_shadow = plan_drop_shadow(scene, p.view);
    p.drop_shadow.screen_rect =
        drop_shadow_screen_rect(p.drop_shadow, p.projection, settings.width, settings.height);
  }
  if (settings.volumes) p.volumes = plan_volumes(scene, p.view);
  if (legacy && settings.legacy_one_pass && p.sun_combiner_scale <= 2) {
    const int size = settings.sun_cube_size;
    p.lit_cube = cache ? cache->tables.lit_cube(p.light_sh_view, p.sun_dir_view, p.sun_radiance,
                                                p.exposure, size)
                       : bake_lit_cube(p.light_sh_view, p.sun_dir_view, p.sun_radiance, p.exposure,
                                       size, sun_cube_directions(size));
  }
  if (settings.volumes && legacy) {
    p.vertex_blend = plan_vertex_blend(scene, p.draws, bounds);
  } else {
    p.vertex_blend.reset(p.draws.size());
  }
  p.meshes = &scene.meshes;
  p.textures = &scene.textures;
  p.geometry_revision = scene.geometry_revision;
  return p;
}

}  // namespace

FramePlan plan_frame(const Scene& scene, const Camera& camera, const PlanSettings& settings) {
  return plan(scene, camera, settings, nullptr, nullptr);
}

FramePlan plan_frame(const Scene& scene, const Camera& camera, const PlanSettings& settings,
                     ShadowCasterCache* shadow_cache) {
  return plan(scene, camera, settings, shadow_cache, nullptr);
}

FramePlan plan_frame(const Scene& scene, const Camera& camera, const PlanSettings& settings,
                     PlanCache* cache) {
  return plan(scene, camera, settings, cache ? &cache->shadows : nullptr, cache);
}

}  // namespace twinlight::core
