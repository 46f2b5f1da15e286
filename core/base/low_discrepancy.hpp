// low_discrepancy.hpp: Halton points, shared by the SSAO rival's sample set (core/ssao/ssao_plan.cpp)
// and the ray-cast ground truth's ball points (core/reference/ao_truth.cpp).
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

namespace twinlight::core {

// The radical inverse of i in `base`: the i-th Halton number in [0, 1).
float halton(uint32_t i, uint32_t base);
// A point of the unit ball, uniform in volume (radius cbrt(u.x), z = 2 u.y - 1, phi = 2 pi u.z),
// from u in [0, 1)^3.
glm::vec3 unit_ball_point(const glm::vec3& u);
// The i-th Halton (2, 3, 5) point of the unit ball.
glm::vec3 halton_ball_point(uint32_t i);

}  // namespace twinlight::core
