#include "core/frame_plan.hpp"

#include <algorithm>
#include <tuple>

#include "core/rig.hpp"
#include "core/view.hpp"
#include "core/volume.hpp"

namespace core {
namespace {

std::vector<DrawItem> plan_draws(const Scene& scene, const glm::mat4& view) {
  std::vector<DrawItem> draws;
  draws.reserve(scene.objects.size());
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& o = scene.objects[i];
    DrawItem d;
    d.object = static_cast<int>(i);
    d.mesh = o.mesh;
    d.model = o.world;
    d.model_view = view * o.world;
    d.normal_view = glm::transpose(glm::inverse(glm::mat3(d.model_view)));
    const Material& material = scene.materials.at(o.material);
    d.albedo = material.base_color;
    d.texture = material.base_color_texture;
    // A texture without coordinates cannot be sampled: the factor alone is the albedo.
    if (scene.meshes.at(o.mesh).uvs.empty()) d.texture = -1;
    draws.push_back(d);
  }
  return draws;
}

bool overlaps(const Bounds& a, const Bounds& b) {
  return glm::all(glm::lessThanEqual(a.min, b.max)) && glm::all(glm::lessThanEqual(b.min, a.max));
}

// The blend at every vertex of every draw that a volume's proxy touches (legacy path).
std::vector<std::vector<float>> plan_vertex_blend(const Scene& scene,
                                                  const std::vector<DrawItem>& draws) {
  std::vector<std::vector<float>> out(draws.size());
  if (scene.volumes.empty()) return out;
  std::vector<Bounds> proxies;
  std::vector<glm::mat4> to_volume;
  for (const Volume& v : scene.volumes) {
    proxies.push_back(
        transform_bounds({glm::vec3(-1.0f), glm::vec3(1.0f)}, volume_proxy_to_world(v)));
    to_volume.push_back(glm::inverse(volume_to_world(v)));
  }
  for (size_t d = 0; d < draws.size(); ++d) {
    const Mesh& mesh = scene.meshes[draws[d].mesh];
    const Bounds wb = transform_bounds(mesh.bounds, draws[d].model);
    bool touched = false;
    for (const Bounds& p : proxies) touched |= overlaps(wb, p);
    if (!touched) continue;
    out[d].resize(mesh.positions.size());
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
      const glm::vec3 p = glm::vec3(draws[d].model * glm::vec4(mesh.positions[i], 1.0f));
      float keep = 1.0f;  // volumes_blend, with the inverses hoisted out of the loop
      for (size_t k = 0; k < scene.volumes.size(); ++k) {
        const Volume& v = scene.volumes[k];
        keep *= 1.0f - volume_falloff(volume_radius(v, to_volume[k], p), v.falloff_start);
      }
      out[d][i] = 1.0f - keep;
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

}  // namespace

FramePlan plan_frame(const Scene& scene, const Camera& camera, const PlanSettings& settings) {
  return plan_frame(scene, camera, settings, nullptr);
}

FramePlan plan_frame(const Scene& scene, const Camera& camera, const PlanSettings& settings,
                     ShadowCasterCache* shadow_cache) {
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

  const Sh9 dark9 = sh_pad9(p.dark_sh_view);
  const int n = settings.sphere_lut_size;
  std::tie(p.ambient_lut_aov, p.dark_lut_aov) =
      bake_sphere_lut_range_pair(p.light_sh_view, dark9, n);
  p.color_lut_gain = 0.5f * p.exposure;
  p.ambient_lut_color = bake_sphere_lut_gain(p.light_sh_view, n, p.color_lut_gain);
  p.dark_lut_color = bake_sphere_lut_gain(dark9, n, p.color_lut_gain);
  const float sun_max = std::max({p.sun_radiance.r, p.sun_radiance.g, p.sun_radiance.b});
  p.direct_aov_gain = sun_max > 0.0f ? 1.0f / sun_max : 1.0f;

  p.draws = plan_draws(scene, p.view);
  p.ssao = plan_ssao(settings.ssao, settings.ssao_reference, scene.settings.ssao_radius,
                     p.projection, settings.height);
  p.shadows = plan_shadows(scene, camera, float(settings.width) / float(settings.height), p.view,
                           settings.shadows, p.draws, shadow_cache);
  p.legacy_shadow = fit_legacy_shadow(scene, camera, float(settings.width) / float(settings.height),
                                      p.view, settings.legacy_shadow);
  if (settings.drop_shadow) p.drop_shadow = plan_drop_shadow(scene, p.view);
  if (settings.volumes) {
    p.volumes = plan_volumes(scene, p.view);
    p.vertex_blend = plan_vertex_blend(scene, p.draws);
  } else {
    p.vertex_blend.resize(p.draws.size());
  }
  p.meshes = &scene.meshes;
  p.textures = &scene.textures;
  p.geometry_revision = scene.geometry_revision;
  return p;
}

}  // namespace core
