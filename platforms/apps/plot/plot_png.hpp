// plot_png.hpp: small PNG plots drawn with OpenImageIO (ImageBufAlgo::render_line, render_box,
// render_text): a scatter (error against milliseconds) and a bar chart (a bar per pass). Shared by
// `twinlight report` and `twinlight bench`, so every figure the project measures can be looked at
// without a plotting dependency beyond OIIO. Text needs a TTF font: DejaVu Sans from Debian's
// fonts-dejavu-core, passed by its path (kFontPath) so no font search can pick another one.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"

namespace platform::plot {

inline constexpr const char* kFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

struct Series {
  std::string label;
  std::vector<std::pair<double, double>> points;  // (x, y)
  std::array<float, 3> color{0.2f, 0.4f, 0.8f};   // linear RGB in [0, 1]
};

struct ScatterDesc {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  int width = 720, height = 480;
};

// Axes with 1-2-5 ticks, each point a marker (a series' points joined in order when it has
// several, a single point labelled beside it), a legend. Both axes start at 0 when the data are
// positive, so ratios can be read off the picture. Errors: no finite point, size out of
// [200, 4096], the font missing, the file not written.
core::Result<bool> write_scatter_png(const ScatterDesc& desc, const std::string& path);

struct Bar {
  std::string label;
  double value = 0.0;
};

struct BarDesc {
  std::string title, unit;
  std::vector<Bar> bars;
  int width = 720, height = 480;
};

// One vertical bar per entry from 0 (negative values go below the axis), its value printed above
// it with the unit, its label below. Errors as write_scatter_png (no bar, a non-finite value).
core::Result<bool> write_bar_png(const BarDesc& desc, const std::string& path);

}  // namespace platform::plot
