#include "core/frame_plan.hpp"

#include <algorithm>

#include "core/rig.hpp"
#include "core/view.hpp"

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
    d.albedo = scene.materials.at(o.material).base_color;
    draws.push_back(d);
  }
  return draws;
}

}  // namespace

FramePlan plan_frame(const Scene& scene, const Camera& camera, const PlanSettings& settings) {
  FramePlan p;
  p.width = settings.width;
  p.height = settings.height;
  p.view = view_matrix(camera);
  p.projection = projection_matrix(camera, float(settings.width) / float(settings.height));
  p.view_projection = p.projection * p.view;
  p.near = camera.near;
  p.far = camera.far;
  p.exposure = scene.settings.exposure;

  // The talk's per-frame step: the rig's lights move into view space and are projected again.
  const glm::mat3 to_view(p.view);
  p.light_sh_view = rig_to_sh(scene.light_rig, to_view);
  p.dark_sh_view = sh_truncate4(rig_to_sh(scene.dark_rig, to_view));
  p.light_poly_view = sh_polynomial(p.light_sh_view);
  p.dark_poly_view = sh_polynomial(p.dark_sh_view);

  p.sun_dir_view = glm::normalize(to_view * scene.sun.from);
  p.sun_radiance = scene.sun.color * scene.sun.intensity;

  p.ambient_lut_aov = bake_sphere_lut_range(p.light_sh_view, settings.sphere_lut_size);
  p.color_lut_gain = 0.5f * p.exposure;
  p.ambient_lut_color =
      bake_sphere_lut_gain(p.light_sh_view, settings.sphere_lut_size, p.color_lut_gain);
  const float sun_max = std::max({p.sun_radiance.r, p.sun_radiance.g, p.sun_radiance.b});
  p.direct_aov_gain = sun_max > 0.0f ? 1.0f / sun_max : 1.0f;

  p.draws = plan_draws(scene, p.view);
  p.meshes = &scene.meshes;
  p.geometry_revision = scene.geometry_revision;
  return p;
}

}  // namespace core
