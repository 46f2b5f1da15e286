#include "core/ssao/ssao_plan.hpp"

#include "core/base/low_discrepancy.hpp"
#include "core/ssao/ssao_pattern.hpp"
#include "core/ssao/ssao_strata.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace twinlight::core {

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
      s.ball_points.push_back(halton_ball_point(i));
      s.ball_points.push_back(-halton_ball_point(i));
    }
    return s;
  }
  if (method == SsaoMethod::kHorizon) {
    constexpr int kSlices = 2, kSteps = 4;
    for (int k = 0; k < kSlices; ++k)
      s.slice_angles.push_back(float(k * std::numbers::pi / kSlices));
    // Evenly spaced, centred in their intervals: (j + 0.5) / steps of the radius.
    for (int j = 0; j < kSteps; ++j) s.step_radii.push_back((float(j) + 0.5f) / kSteps);
    return s;
  }
  s.back_faces = method == SsaoMethod::kVolumetric;
  if (method == SsaoMethod::kVolumetric) {
    s.second_front = true;
    s.stratum_pairs = 3;  // 6 lines a pixel, as the talk's pattern has beside its free centre
    s.strata = ssao_stratified_points(s.tile_angles, s.stratum_pairs);
    return s;
  }
  const SsaoPattern& pattern = default_ssao_pattern();
  s.points = pattern.points;
  s.weights = pattern.volume;
  return s;
}

}  // namespace twinlight::core
