// plot_desc.hpp: what a plot shows, independent of how it is drawn: a scatter (error against
// milliseconds) and a bar chart (a bar per pass). plot_png.hpp draws them into PNGs (OIIO),
// plot_svg.hpp into SVG text; both share the axis and number helpers below.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace twinlight::plot {

struct Series {
  std::string label;
  std::vector<std::pair<double, double>> points;  // (x, y)
  std::array<float, 3> color{0.2f, 0.4f, 0.8f};   // RGB in [0, 1], written as 8-bit values
};

struct ScatterDesc {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  int width = 720, height = 480;
};

struct Bar {
  std::string label;
  double value = 0.0;
};

struct BarDesc {
  std::string title, unit;
  std::vector<Bar> bars;
  int width = 720, height = 480;
};

// The bar colours, in order (a bar takes palette[i % size]).
inline constexpr std::array<std::array<float, 3>, 6> kBarPalette{{{0.20f, 0.40f, 0.80f},
                                                                  {0.85f, 0.45f, 0.15f},
                                                                  {0.25f, 0.65f, 0.30f},
                                                                  {0.75f, 0.25f, 0.30f},
                                                                  {0.55f, 0.40f, 0.75f},
                                                                  {0.55f, 0.55f, 0.55f}}};

// An axis from lo to hi with a tick every step.
struct Axis {
  double lo, hi, step;
};

// Ticks at 1, 2 or 5 times a power of ten, about `target` of them over [lo, hi].
Axis nice_axis(double lo, double hi, int target);

// A tick label with as many decimals as the step needs ("0.25", "10").
std::string format_tick(double v, double step);

// A value beside a mark or above a bar: three significant digits.
std::string format_value(double v);

// The finite data range of a scatter: false when it has no finite point.
struct Range {
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
};
bool scatter_range(const ScatterDesc& desc, Range* r);

// The scatter's axes: from 0 when the data are positive (the eye reads ratios off a plot).
Axis scatter_x_axis(const Range& r);
Axis scatter_y_axis(const Range& r);

// The bar chart's y axis, over the bars' values and 0, with some room above and below.
Axis bar_axis(const BarDesc& desc);

}  // namespace twinlight::plot
