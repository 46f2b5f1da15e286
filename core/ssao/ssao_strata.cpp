#include "core/ssao/ssao_strata.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace twinlight::core {
namespace {

// The bits of k in [0, n) reversed, n a power of two.
int bit_reverse(int k, int n) {
  int r = 0;
  for (int bit = 1; bit < n; bit <<= 1) r = (r << 1) | ((k & bit) ? 1 : 0);
  return r;
}

}  // namespace

double ssao_volume_within(double r) {
  const double q = std::clamp(1.0 - r * r, 0.0, 1.0);
  return 1.0 - q * std::sqrt(q);
}

double ssao_radius_of_volume(double f) {
  const double rest = std::clamp(1.0 - f, 0.0, 1.0);
  return std::sqrt(std::max(0.0, 1.0 - std::cbrt(rest * rest)));
}

std::vector<glm::vec2> ssao_stratified_points(const std::vector<float>& tile_angles, int pairs) {
  const int n = int(tile_angles.size());
  if (pairs < 1 || n < 1 || (n & (n - 1)) != 0) return {};
  const double pi = std::numbers::pi, spacing = pi / n;
  std::vector<glm::vec2> points;
  points.reserve(size_t(n) * pairs);
  for (int k = 0; k < n; ++k) {
    const double a = tile_angles[k];
    const int level = int(std::lround(a / spacing)) % n;
    const double u = (bit_reverse(level, n) + 0.5) / n;
    for (int i = 0; i < pairs; ++i) {
      const double offset = std::fmod(u + double(i) / pairs, 1.0);
      const double r = ssao_radius_of_volume((i + offset) / pairs);
      const double angle = a + i * pi / pairs;
      points.emplace_back(float(r * std::cos(angle)), float(r * std::sin(angle)));
    }
  }
  return points;
}

}  // namespace twinlight::core
