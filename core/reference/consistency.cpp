#include "core/reference/consistency.hpp"

#include <cmath>
#include <cstdio>

namespace twinlight::core {

ConsistencyReport compare_backends(const Frame& ref, const Frame& test) {
  ConsistencyReport r;
  const size_t n = static_cast<size_t>(ref.width) * ref.height;
  const Aov& dr = ref.aovs.at(AovId::kDepth);
  const Aov& dt = test.aovs.at(AovId::kDepth);
  const Aov& normal = ref.aovs.at(AovId::kNormal);
  std::vector<uint8_t> front(n, 0), steep(n, 0), all(n, 0);
  for (size_t p = 0; p < n; ++p) {
    const bool a = dr.data[p] > 0.0f, b = dt.data[p] > 0.0f;
    if (!a && !b) continue;
    const float* na = &normal.data[3 * p];
    const float* nb = &test.aovs.at(AovId::kNormal).data[3 * p];
    const float agree = na[0] * nb[0] + na[1] * nb[1] + na[2] * nb[2];
    if (a != b || std::abs(dr.data[p] - dt.data[p]) > 0.005f * dr.data[p] || agree < 0.9f) {
      ++r.coverage_mismatch;
      continue;
    }
    ++r.covered;
    all[p] = 1;
    (normal.data[3 * p + 2] >= kFrontNormalZ ? front : steep)[p] = 1;
  }
  const int w = ref.width, h = ref.height;
  r.ambient_front = compare_masked(ref.aovs.at(AovId::kAmbient), test.aovs.at(AovId::kAmbient), w, h, front);
  r.ambient_steep = compare_masked(ref.aovs.at(AovId::kAmbient), test.aovs.at(AovId::kAmbient), w, h, steep);
  r.direct_front = compare_masked(ref.aovs.at(AovId::kDirect), test.aovs.at(AovId::kDirect), w, h, front);
  r.direct_all = compare_masked(ref.aovs.at(AovId::kDirect), test.aovs.at(AovId::kDirect), w, h, all);
  return r;
}

std::string ConsistencyReport::summary() const {
  char buf[512];
  std::snprintf(
      buf, sizeof buf,
      "ambient PSNR %.2f dB (front, %zu px, max err %.4f) | %.2f dB (steep, %zu px, max err %.4f); "
      "direct PSNR %.2f dB (front) | %.2f dB (all covered); %zu px covered, %zu coverage "
      "mismatches",
      ambient_front.psnr_db, ambient_front.pixels, ambient_front.max_error, ambient_steep.psnr_db,
      ambient_steep.pixels, ambient_steep.max_error, direct_front.psnr_db, direct_all.psnr_db,
      covered, coverage_mismatch);
  return buf;
}

}  // namespace twinlight::core
