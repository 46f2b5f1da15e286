#include "core/shadows/cascades.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "core/base/view.hpp"

namespace twinlight::core {

ShadowSettings resolve_shadow_settings(const ShadowSettings& s, const RenderSettings& scene) {
  ShadowSettings r = s;
  if (r.cascades <= 0) r.cascades = scene.shadow_cascades > 0 ? scene.shadow_cascades : 3;
  if (r.resolution <= 0) r.resolution = scene.shadow_resolution > 0 ? scene.shadow_resolution : 512;
  if (r.max_distance <= 0.0f)
    r.max_distance = scene.shadow_max_distance > 0.0f ? scene.shadow_max_distance : 80.0f;
  if (r.pancake == Pancake::kUnset) r.pancake = scene.shadow_pancake;
  if (r.pancake == Pancake::kUnset) r.pancake = Pancake::kDepthClamp;
  r.cascades = std::clamp(r.cascades, 1, kMaxCascades);
  r.resolution = std::clamp(r.resolution, 16, 8192);
  r.split_lambda = std::clamp(r.split_lambda, 0.0f, 1.0f);
  return r;
}

std::vector<float> practical_splits(float near, float far, int cascades, float lambda) {
  std::vector<float> z(cascades + 1);
  for (int i = 0; i <= cascades; ++i) {
    const float t = float(i) / float(cascades);
    const float log_split = near * std::pow(far / near, t);
    const float uniform_split = near + (far - near) * t;
    z[i] = lambda * log_split + (1.0f - lambda) * uniform_split;
  }
  z.front() = near;
  z.back() = far;
  return z;
}

glm::mat3 light_rotation(const glm::vec3& sun_from) {
  const glm::vec3 back = glm::normalize(sun_from);  // light space +Z: toward the sun
  const glm::vec3 helper =
      std::abs(back.y) < 0.99f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(1.0f, 0.0f, 0.0f);
  const glm::vec3 right = glm::normalize(glm::cross(helper, back));
  const glm::vec3 up = glm::cross(back, right);
  return glm::transpose(glm::mat3(right, up, back));  // rows: right, up, back
}

glm::vec2 slice_sphere(float fov_y_rad, float aspect, float n, float f) {
  const float ty = std::tan(0.5f * fov_y_rad), tx = ty * aspect;
  const float k2 = tx * tx + ty * ty;  // squared half-diagonal slope
  // Equal distances to a near corner and a far corner: z = (f + n)(1 + k^2) / 2, at most f.
  const float z = std::min(f, 0.5f * (f + n) * (1.0f + k2));
  const float r =
      std::sqrt(std::max((z - n) * (z - n) + n * n * k2, (f - z) * (f - z) + f * f * k2));
  return {z, r};
}

CascadeFit fit_cascade(const Camera& camera, float aspect, const glm::vec3& sun_from,
                       float near_split, float far_split, int resolution) {
  CascadeFit c;
  c.near_split = near_split;
  c.far_split = far_split;
  const glm::vec2 zs = slice_sphere(glm::radians(camera.fov_y_deg), aspect, near_split, far_split);
  // Rounded up so that float noise in the split depths cannot change the map's scale: to 1/64 m,
  // finer below a metre (a millimetre model's cascades would otherwise all be 1/64 m wide) and
  // coarser where 1/64 m is below float resolution.
  const float octave = std::exp2(std::floor(std::log2(std::max(zs.y, 1e-30f))));
  float step = octave < 1.0f ? octave / 64.0f : 1.0f / 64.0f;
  step = std::max(step, octave * 0x1p-16f);
  c.radius = std::ceil(zs.y / step) * step;
  const glm::vec3 forward = glm::normalize(camera.target - camera.position);
  const glm::vec3 center_world = camera.position + forward * zs.x;
  const glm::mat3 rot = light_rotation(sun_from);
  c.texel_world = 2.0f * c.radius / float(resolution);
  // Snapped to whole texels across the map, and its depth to whole texels too.
  c.center_light = glm::floor(rot * center_world / c.texel_world + 0.5f) * c.texel_world;
  const float l = c.center_light.x - c.radius, r = c.center_light.x + c.radius;
  const float b = c.center_light.y - c.radius, t = c.center_light.y + c.radius;
  // Light space looks down -Z: distance d = -z. The near plane sits on the sphere (pancaking).
  const float d_center = -c.center_light.z;
  c.depth_range = 2.0f * c.radius;
  const glm::mat4 proj = glm::ortho(l, r, b, t, d_center - c.radius, d_center + c.radius);
  c.view_projection = proj * glm::mat4(rot);
  return c;
}

}  // namespace twinlight::core
