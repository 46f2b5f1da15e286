#include "core/reference/shadow_truth.hpp"

#include <algorithm>
#include <limits>
#include <thread>
#include <vector>

#include "core/reference/ao_truth.hpp"

namespace twinlight::core {

ShadowReference shadow_reference(const Scene& scene, const FramePlan& plan) {
  const SceneRaycaster caster(scene);
  const int w = plan.width, h = plan.height;
  ShadowReference out;
  out.visibility = {1, std::vector<float>(static_cast<size_t>(w) * h, 1.0f)};
  out.depth = {1, std::vector<float>(static_cast<size_t>(w) * h, 0.0f)};
  const glm::mat4 to_world = glm::inverse(plan.view);
  const glm::vec3 eye = glm::vec3(to_world[3]);
  const glm::vec3 sun = glm::normalize(scene.sun.from);
  constexpr float kInf = std::numeric_limits<float>::infinity();
  auto rows = [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      for (int x = 0; x < w; ++x) {
        const glm::vec4 v = plan.inverse_projection *
                            glm::vec4((x + 0.5f) / w * 2 - 1, 1 - (y + 0.5f) / h * 2, 1, 1);
        const glm::vec3 dir_view = glm::normalize(glm::vec3(v) / v.w);
        const glm::vec3 dir = glm::mat3(to_world) * dir_view;
        const SceneRaycaster::Hit hit = caster.cast(eye, dir, plan.near / -dir_view.z, kInf);
        if (hit.object < 0) continue;
        const size_t i = size_t(y) * w + x;
        out.depth.data[i] = hit.t * -dir_view.z;
        const glm::vec3 n = glm::dot(hit.normal, dir) > 0.0f ? -hit.normal : hit.normal;
        if (glm::dot(n, sun) <= 0.0f) {
          out.visibility.data[i] = 0.0f;
          continue;
        }
        // Off the surface along its normal, by a step that grows with the distance (float ulps).
        const glm::vec3 p = eye + hit.t * dir + n * (1e-4f * std::max(1.0f, hit.t));
        out.visibility.data[i] = caster.occluded(p, sun, 0.0f, kInf) ? 0.0f : 1.0f;
      }
    }
  };
  const int threads = std::max(1u, std::min(4u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(rows, h * t / threads, h * (t + 1) / threads);
  for (std::thread& t : pool) t.join();
  return out;
}

namespace {

// Per pixel: is a covered pixel of each side of 0.5 within `r` (Chebyshev)? bit 0 dark, bit 1 lit.
std::vector<uint8_t> sides_within(const std::vector<uint8_t>& side, int w, int h, int r) {
  std::vector<uint8_t> rows(side.size(), 0), out(side.size(), 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      uint8_t m = 0;
      for (int k = std::max(0, x - r); k <= std::min(w - 1, x + r); ++k)
        m |= side[size_t(y) * w + k];
      rows[size_t(y) * w + x] = m;
    }
  }
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      uint8_t m = 0;
      for (int k = std::max(0, y - r); k <= std::min(h - 1, y + r); ++k)
        m |= rows[size_t(k) * w + x];
      out[size_t(y) * w + x] = m;
    }
  }
  return out;
}

}  // namespace

ShadowAgreement shadow_agreement(const Aov& a, const Aov& depth_a, const Aov& b, const Aov& depth_b,
                                 int width, int height, int band_px) {
  const size_t n = size_t(width) * height;
  std::vector<uint8_t> covered(n), side_a(n, 0), side_b(n, 0);
  for (size_t i = 0; i < n; ++i) {
    covered[i] = depth_a.data[i] > 0.0f && depth_b.data[i] > 0.0f;
    if (!covered[i]) continue;
    side_a[i] = a.data[i] >= 0.5f ? 2 : 1;
    side_b[i] = b.data[i] >= 0.5f ? 2 : 1;
  }
  const std::vector<uint8_t> near_a = sides_within(side_a, width, height, band_px);
  const std::vector<uint8_t> near_b = sides_within(side_b, width, height, band_px);
  ShadowAgreement r;
  for (size_t i = 0; i < n; ++i) {
    if (!covered[i]) continue;
    if (near_a[i] == 3 || near_b[i] == 3) {
      ++r.near_edge;
      continue;
    }
    ++r.pixels;
    r.agree += side_a[i] == side_b[i];
    r.shadowed_b += side_b[i] == 1;
  }
  return r;
}

}  // namespace twinlight::core
