#include "core/reference/ao_cosine_truth.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <thread>
#include <vector>

#include "core/reference/ao_truth.hpp"
#include "core/base/low_discrepancy.hpp"

namespace twinlight::core {

Aov ao_cosine_truth(const Scene& scene, const FramePlan& plan, const Aov& depth, float radius,
                    int samples) {
  const SceneRaycaster caster(scene);
  const int w = plan.width, h = plan.height;
  Aov out{1, std::vector<float>(static_cast<size_t>(w) * h, 0.5f)};
  const glm::mat4 to_world = glm::inverse(plan.view);
  const glm::vec3 eye = glm::vec3(to_world[3]);
  auto rows = [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      for (int x = 0; x < w; ++x) {
        if (depth.data[size_t(y) * w + x] <= 0.0f) continue;
        const glm::vec4 v = plan.inverse_projection *
                            glm::vec4((x + 0.5f) / w * 2 - 1, 1 - (y + 0.5f) / h * 2, 1, 1);
        const glm::vec3 ray =
            glm::normalize(glm::mat3(to_world) * (glm::vec3(v) / v.w));  // world direction
        const SceneRaycaster::Hit hit = caster.cast(eye, ray, 0.0f, 1e30f);
        if (hit.object < 0) continue;
        const float t = hit.t;
        glm::vec3 n = hit.normal;
        if (glm::dot(n, ray) > 0) n = -n;  // the side the camera sees
        const glm::vec3 p = eye + ray * t + n * (1e-4f * (1.0f + t));
        // An orthonormal frame about n.
        const glm::vec3 a = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
        const glm::vec3 u = glm::normalize(glm::cross(a, n)), b = glm::cross(n, u);
        const uint32_t id = uint32_t(y * w + x);
        const glm::vec2 shift(halton(id + 7, 7), halton(id + 7, 11));
        int open = 0;
        for (int i = 0; i < samples; ++i) {
          // Cosine-weighted (Malley): a uniform point of the unit disk lifted to the hemisphere.
          const float u1 = std::fmod(halton(uint32_t(i) + 1, 2) + shift.x, 1.0f),
                      u2 = std::fmod(halton(uint32_t(i) + 1, 3) + shift.y, 1.0f);
          const float r = std::sqrt(u1), phi = 2.0f * std::numbers::pi_v<float> * u2;
          const glm::vec3 d = u * (r * std::cos(phi)) + b * (r * std::sin(phi)) +
                              n * std::sqrt(std::max(0.0f, 1.0f - u1));
          open += caster.occluded(p, d, 0.0f, radius) ? 0 : 1;
        }
        out.data[size_t(y) * w + x] = 1.0f - 0.5f * float(open) / float(samples);
      }
    }
  };
  const int threads = std::max(1u, std::min(4u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (int i = 0; i < threads; ++i) pool.emplace_back(rows, h * i / threads, h * (i + 1) / threads);
  for (std::thread& t : pool) t.join();
  return out;
}

}  // namespace twinlight::core
