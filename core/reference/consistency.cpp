#include "core/reference/consistency.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>

namespace twinlight::core {
namespace {

Aov srgb_aov(const Frame& f) {
  Aov a{3, std::vector<float>(static_cast<size_t>(f.width) * f.height * 3)};
  for (size_t p = 0; p < a.data.size() / 3; ++p) {
    for (int c = 0; c < 3; ++c) a.data[3 * p + c] = f.color[4 * p + c] / 255.0f;
  }
  return a;
}

}  // namespace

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
  if (ref.color.size() == 4 * n && test.color.size() == 4 * n) {
    r.color = compare_masked(srgb_aov(ref), srgb_aov(test), w, h, all);
    r.color_over_5_share = share_differing(ref.color, test.color, 5);
  }
  return r;
}

double share_differing(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b,
                       int threshold) {
  const size_t n = std::min(a.size(), b.size()) / 4;
  size_t over = 0;
  for (size_t p = 0; p < n; ++p) {
    bool differs = false;
    for (int c = 0; c < 3; ++c) differs = differs || std::abs(a[4 * p + c] - b[4 * p + c]) > threshold;
    over += differs;
  }
  return n ? double(over) / double(n) : 0.0;
}

std::string ConsistencyReport::summary() const {
  char buf[512];
  std::snprintf(
      buf, sizeof buf,
      "ambient PSNR %.2f dB (front, %zu px, max err %.4f) | %.2f dB (steep, %zu px, max err %.4f); "
      "direct PSNR %.2f dB (front) | %.2f dB (all covered); %zu px covered, %zu coverage "
      "mismatches; colour %.2f dB, %.3f %% of pixels over 5/255",
      ambient_front.psnr_db, ambient_front.pixels, ambient_front.max_error, ambient_steep.psnr_db,
      ambient_steep.pixels, ambient_steep.max_error, direct_front.psnr_db, direct_all.psnr_db,
      covered, coverage_mismatch, color.psnr_db, 100.0 * color_over_5_share);
  return buf;
}

}  // namespace twinlight::core
