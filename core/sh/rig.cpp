#include "core/sh/rig.hpp"

#include <algorithm>

#include "core/sh/environment.hpp"

namespace twinlight::core {

glm::vec3 rig_axis_direction(int axis) {
  static const std::array<glm::vec3, 6> kDirs = {glm::vec3(1, 0, 0), glm::vec3(-1, 0, 0),
                                                 glm::vec3(0, 1, 0), glm::vec3(0, -1, 0),
                                                 glm::vec3(0, 0, 1), glm::vec3(0, 0, -1)};
  return kDirs[axis];
}

glm::vec3 rig_exact_ambient(const RigDesc& rig, const glm::vec3& n) {
  glm::vec3 sum(0.0f);
  for (int a = 0; a < 6; ++a)
    sum += rig.axes[a] * std::max(0.0f, glm::dot(n, rig_axis_direction(a)));
  for (const DirectionalLight& l : rig.lights) {
    sum += l.color * l.intensity * std::max(0.0f, glm::dot(n, l.from));
  }
  if (rig.sh9_radiance) sum += sh_eval(sh_from_radiance(*rig.sh9_radiance), n);
  if (rig.environment) sum += sh_eval(environment_to_sh(*rig.environment), n);
  return sum;
}

Sh9 rig_to_sh(const RigDesc& rig, const glm::mat3& rotation) {
  Sh9 sum{};
  for (int a = 0; a < 6; ++a) {
    if (rig.axes[a] == glm::vec3(0.0f)) continue;
    sum = sh_add(sum, sh_project_directional(rotation * rig_axis_direction(a), rig.axes[a]));
  }
  for (const DirectionalLight& l : rig.lights) {
    sum = sh_add(sum,
                 sh_project_directional(glm::normalize(rotation * l.from), l.color * l.intensity));
  }
  if (rig.sh9_radiance) {
    sum = sh_add(sum, sh_rotate(sh_from_radiance(*rig.sh9_radiance), rotation));
  }
  if (rig.environment) sum = sh_add(sum, environment_to_sh(*rig.environment, rotation));
  return sum;
}

glm::vec3 rig_truncation_bound(const RigDesc& rig) {
  glm::vec3 total(0.0f);
  for (const glm::vec3& a : rig.axes) total += glm::abs(a);
  for (const DirectionalLight& l : rig.lights) total += glm::abs(l.color * l.intensity);
  return total * kClampedCosineMaxError;
}

}  // namespace twinlight::core
