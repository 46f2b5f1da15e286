#include "core/reference/shadow_error.hpp"

#include <algorithm>

namespace twinlight::core {
namespace {

struct Sum {
  double abs = 0.0;
  size_t wrong = 0, pixels = 0;
  void add(float e) {
    abs += e;
    wrong += e > 0.5f;
    ++pixels;
  }
  ShadowErrorPart part() const {
    ShadowErrorPart p;
    p.pixels = pixels;
    if (pixels) {
      p.mean_abs = abs / double(pixels);
      p.wrong_share = double(wrong) / double(pixels);
    }
    return p;
  }
};

}  // namespace

ShadowError shadow_error(const Aov& shadow, const Aov& depth, const Aov& direct,
                         const ShadowReference& ref) {
  Sum lit, all;
  const size_t n = std::min({depth.data.size(), ref.depth.data.size(), shadow.data.size()});
  const size_t dc = direct.channels > 0 ? size_t(direct.channels) : 1;
  for (size_t q = 0; q < n; ++q) {
    const float zr = ref.depth.data[q], zb = depth.data[q];
    if (zr <= 0.0f || zb <= 0.0f || std::abs(zr - zb) > 0.005f * zr) continue;
    const float e = std::abs(shadow.data[q] - ref.visibility.data[q]);
    all.add(e);
    float d = 0.0f;  // the direct AOV's brightest channel: > 0 where the surface faces the sun
    for (size_t c = 0; c < dc && q * dc + c < direct.data.size(); ++c)
      d = std::max(d, direct.data[q * dc + c]);
    if (d > 0.0f) lit.add(e);
  }
  return {lit.part(), all.part()};
}

}  // namespace twinlight::core
