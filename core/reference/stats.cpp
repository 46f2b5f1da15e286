// stats.cpp: median and covered-pixel RMSE (stats.hpp).
#include "core/reference/stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace twinlight::core {

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double rmse_covered(const Aov& a, const Aov& truth, const Aov& depth) {
  const size_t n_px = depth.data.size() / static_cast<size_t>(std::max(1, depth.channels));
  const int ca = std::max(1, a.channels), ct = std::max(1, truth.channels),
            cd = std::max(1, depth.channels);
  if (a.data.size() != n_px * ca || truth.data.size() != n_px * ct)
    return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  size_t n = 0;
  for (size_t p = 0; p < n_px; ++p) {
    if (!(depth.data[p * cd] > 0.0f)) continue;
    const double d = static_cast<double>(a.data[p * ca]) - truth.data[p * ct];
    sum += d * d;
    ++n;
  }
  return n ? std::sqrt(sum / static_cast<double>(n)) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace twinlight::core
