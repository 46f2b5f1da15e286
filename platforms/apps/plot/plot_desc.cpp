// plot_desc.cpp: the axis and number helpers of plot_desc.hpp, shared by the PNG and SVG writers.
#include "platforms/apps/plot/plot_desc.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace twinlight::plot {

Axis nice_axis(double lo, double hi, int target) {
  if (!(hi > lo)) {
    const double pad = lo == 0.0 ? 1.0 : std::fabs(lo) * 0.1;
    lo -= pad;
    hi += pad;
  }
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  return {std::floor(lo / step + 1e-9) * step, std::ceil(hi / step - 1e-9) * step, step};
}

std::string format_tick(double v, double step) {
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  return fmt::format("{:.{}f}", std::fabs(v) < step * 1e-6 ? 0.0 : v, decimals);
}

std::string format_value(double v) { return fmt::format("{:.3g}", v); }

bool scatter_range(const ScatterDesc& desc, Range* r) {
  size_t n = 0;
  for (const Series& s : desc.series) {
    for (const auto& [x, y] : s.points) {
      if (!std::isfinite(x) || !std::isfinite(y)) continue;
      r->xmin = std::min(r->xmin, x), r->xmax = std::max(r->xmax, x);
      r->ymin = std::min(r->ymin, y), r->ymax = std::max(r->ymax, y);
      ++n;
    }
  }
  return n > 0;
}

Axis scatter_x_axis(const Range& r) {
  return nice_axis(std::min(0.0, r.xmin), r.xmax * 1.08 - std::min(0.0, r.xmin) * 0.08, 6);
}

Axis scatter_y_axis(const Range& r) {
  return nice_axis(std::min(0.0, r.ymin), r.ymax * 1.08 - std::min(0.0, r.ymin) * 0.08, 5);
}

Axis bar_axis(const BarDesc& desc) {
  double lo = 0.0, hi = 0.0;
  for (const Bar& b : desc.bars) lo = std::min(lo, b.value), hi = std::max(hi, b.value);
  return nice_axis(lo * 1.12, hi * 1.12, 5);
}

}  // namespace twinlight::plot
