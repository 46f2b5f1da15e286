#include "core/ssao_plan.hpp"

#include "core/ssao_pattern.hpp"

namespace core {

SsaoPlan plan_ssao(SsaoMethod method, bool reference, float radius, const glm::mat4& projection,
                   int height) {
  SsaoPlan s;
  s.method = method;
  s.reference = reference;
  s.radius = radius;
  // A length L at view depth z covers L * P[1][1] / z in NDC, i.e. that times height / 2 pixels.
  s.pixels_per_unit = projection[1][1] * 0.5f * float(height);
  if (method == SsaoMethod::kOff) return s;
  const SsaoPattern& pattern = default_ssao_pattern();
  s.points = pattern.points;
  s.weights = pattern.volume;
  s.tile_angles = ssao_rotation_tile(s.tile_size);
  return s;
}

}  // namespace core
