// plot_png.hpp: small PNG plots drawn with OpenImageIO (ImageBufAlgo::render_line, render_box,
// render_text): a scatter (error against milliseconds) and a bar chart (a bar per pass), of the
// descriptions in plot_desc.hpp. Used by `twinlight bench --plot` (the report inlines the same
// descriptions as SVG, plot_svg.hpp), so every figure the project measures can be looked at
// without a plotting dependency beyond OIIO. Text needs a TTF font: DejaVu Sans from Debian's
// fonts-dejavu-core, passed by its path (kFontPath) so no font search can pick another one.
#pragma once

#include <string>

#include "core/base/error.hpp"
#include "platforms/apps/plot/plot_desc.hpp"

namespace twinlight::plot {

inline constexpr const char* kFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// Axes with 1-2-5 ticks, each point a marker (a series' points joined in order when it has
// several, a single point labelled beside it), a legend. Both axes start at 0 when the data are
// positive, so ratios can be read off the picture. Errors: no finite point, size out of
// [200, 4096], the font missing, the file not written.
core::Status write_scatter_png(const ScatterDesc& desc, const std::string& path);

// One vertical bar per entry from 0 (negative values go below the axis), its value printed above
// it with the unit, its label below. Errors as write_scatter_png (no bar, a non-finite value).
core::Status write_bar_png(const BarDesc& desc, const std::string& path);

}  // namespace twinlight::plot
