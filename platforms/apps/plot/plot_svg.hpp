// plot_svg.hpp: the plots of plot_desc.hpp as SVG text, to inline in an HTML page (the report):
// axes, grid, 1-2-5 ticks, labels, the title and the legend are <text>, set in the browser's
// sans-serif, so they stay sharp at any zoom and need no font file. Same layout and rules as
// plot_png.hpp; the <svg> has a viewBox of width x height and scales to its container.
#pragma once

#include <string>

#include "core/base/error.hpp"
#include "platforms/apps/plot/plot_desc.hpp"

namespace twinlight::plot {

// XML-escapes & < > " ' (for text and attribute values).
std::string xml_escape(const std::string& s);

// An <svg> element; `id`, when not empty, becomes its id attribute. A series' points are joined
// in order when it has several, a single point is labelled beside it with its (x, y). Errors: no
// finite point, size out of [200, 4096].
core::Result<std::string> scatter_svg(const ScatterDesc& desc, const std::string& id = "");

// One bar per entry from 0, its value and unit above it, its label below (labels that would
// overlap alternate between two rows). Errors: no bar, a non-finite value, size as above.
core::Result<std::string> bar_svg(const BarDesc& desc, const std::string& id = "");

}  // namespace twinlight::plot
