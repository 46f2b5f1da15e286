#include "core/base/low_discrepancy.hpp"

#include <algorithm>
#include <cmath>

namespace twinlight::core {

float halton(uint32_t i, uint32_t base) {
  float f = 1.0f, r = 0.0f;
  for (; i > 0; i /= base) {
    f /= float(base);
    r += f * float(i % base);
  }
  return r;
}

glm::vec3 unit_ball_point(const glm::vec3& u) {
  const float r = std::cbrt(u.x), z = 2.0f * u.y - 1.0f, phi = 6.2831853f * u.z;
  const float s = std::sqrt(std::max(0.0f, 1.0f - z * z));
  return r * glm::vec3(s * std::cos(phi), s * std::sin(phi), z);
}

glm::vec3 halton_ball_point(uint32_t i) {
  return unit_ball_point({halton(i, 2), halton(i, 3), halton(i, 5)});
}

}  // namespace twinlight::core
