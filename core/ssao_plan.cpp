#include "core/ssao_plan.hpp"

#include "core/ssao_pattern.hpp"

#include <algorithm>
#include <cmath>

namespace core {
namespace {

float halton(uint32_t i, uint32_t base) {
  float f = 1.0f, r = 0.0f;
  for (; i > 0; i /= base) {
    f /= float(base);
    r += f * float(i % base);
  }
  return r;
}

// The i-th point of the unit ball, uniform in volume: radius cbrt(u), a uniform direction.
glm::vec3 ball_point(uint32_t i) {
  const float r = std::cbrt(halton(i, 2)), z = 2.0f * halton(i, 3) - 1.0f,
              phi = 6.2831853f * halton(i, 5);
  const float s = std::sqrt(std::max(0.0f, 1.0f - z * z));
  return r * glm::vec3(s * std::cos(phi), s * std::sin(phi), z);
}

}  // namespace

SsaoPlan plan_ssao(SsaoMethod method, bool reference, float radius, const glm::mat4& projection,
                   int height) {
  SsaoPlan s;
  s.method = method;
  s.reference = reference;
  s.radius = radius;
  // A length L at view depth z covers L * P[1][1] / z in NDC, i.e. that times height / 2 pixels.
  s.pixels_per_unit = projection[1][1] * 0.5f * float(height);
  if (method == SsaoMethod::kOff) return s;
  s.tile_angles = ssao_rotation_tile(s.tile_size);
  if (method == SsaoMethod::kPoints) {
    // 8 Halton points and their mirrors: balanced, so the rival reads a plane as 0.5 (its best
    // case).
    for (uint32_t i = 1; i <= 8; ++i) {
      s.ball_points.push_back(ball_point(i));
      s.ball_points.push_back(-ball_point(i));
    }
    return s;
  }
  const SsaoPattern& pattern = default_ssao_pattern();
  s.points = pattern.points;
  s.weights = pattern.volume;
  return s;
}

}  // namespace core
