#include "core/sh/volume.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace twinlight::core {
namespace {

glm::mat4 rotation(const glm::vec3& deg) {
  const glm::mat4 rx = glm::rotate(glm::mat4(1.0f), glm::radians(deg.x), glm::vec3(1, 0, 0));
  const glm::mat4 ry = glm::rotate(glm::mat4(1.0f), glm::radians(deg.y), glm::vec3(0, 1, 0));
  const glm::mat4 rz = glm::rotate(glm::mat4(1.0f), glm::radians(deg.z), glm::vec3(0, 0, 1));
  return rz * ry * rx;
}

}  // namespace

glm::mat4 volume_to_world(const Volume& v) {
  return glm::translate(glm::mat4(1.0f), v.center) * rotation(v.rotation_deg) *
         glm::scale(glm::mat4(1.0f), 0.5f * v.size);
}

glm::mat4 volume_proxy_to_world(const Volume& v) {
  return volume_to_world(v) * glm::scale(glm::mat4(1.0f), glm::vec3(v.scale_bias));
}

glm::vec3 cube_to_ball(const glm::vec3& c) {
  const glm::vec3 s = c * c;
  return {c.x * std::sqrt(std::max(0.0f, 1.0f - s.y / 2 - s.z / 2 + s.y * s.z / 3)),
          c.y * std::sqrt(std::max(0.0f, 1.0f - s.z / 2 - s.x / 2 + s.z * s.x / 3)),
          c.z * std::sqrt(std::max(0.0f, 1.0f - s.x / 2 - s.y / 2 + s.x * s.y / 3))};
}

float volume_radius(const Volume& v, const glm::mat4& world_to_volume, const glm::vec3& p_world) {
  return volume_radius_unit(v, glm::vec3(world_to_volume * glm::vec4(p_world, 1.0f)));
}

float volume_radius_unit(const Volume& v, const glm::vec3& u) {
  if (v.shape == Volume::Shape::kSphere) return glm::length(u);
  if (std::max({std::abs(u.x), std::abs(u.y), std::abs(u.z)}) > 1.0f) return 2.0f;
  return glm::length(cube_to_ball(u));
}

float volume_falloff(float radius, float falloff_start) {
  return std::clamp((1.0f - radius) / (1.0f - falloff_start), 0.0f, 1.0f);
}

float volume_blend(const Volume& v, const glm::vec3& p_world) {
  return volume_falloff(volume_radius(v, glm::inverse(volume_to_world(v)), p_world),
                        v.falloff_start);
}

float volumes_blend(const std::vector<Volume>& volumes, const glm::vec3& p_world) {
  float keep = 1.0f;  // the product of (1 - b_i)
  for (const Volume& v : volumes) keep *= 1.0f - volume_blend(v, p_world);
  return 1.0f - keep;
}

}  // namespace twinlight::core
