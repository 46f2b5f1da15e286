// plot_svg.cpp: the scatter and bar plots of plot_svg.hpp, written as SVG text with {fmt}.
#include "platforms/apps/plot/plot_svg.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>

namespace twinlight::plot {
namespace {

constexpr const char* kGrid = "#e0e0e0";
constexpr const char* kAxis = "#404040";

struct Area {
  double x0, y0, x1, y1;  // x0 < x1, y0 (top) < y1 (bottom)
};

core::Status check_size(int width, int height) {
  if (width < 200 || width > 4096 || height < 200 || height > 4096)
    return core::bad_input(fmt::format("plot: size {}x{} out of [200, 4096]", width, height));
  return {};
}

std::string rgb(const std::array<float, 3>& c) {
  const auto to8 = [](float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); };
  return fmt::format("#{:02x}{:02x}{:02x}", to8(c[0]), to8(c[1]), to8(c[2]));
}

// The SVG writer: appends elements to one string.
class Svg {
 public:
  Svg(int width, int height, const std::string& id, const std::string& title) {
    fmt::format_to(std::back_inserter(s_),
                   "<svg xmlns=\"http://www.w3.org/2000/svg\"{} class=\"plot\" viewBox=\"0 0 {} {}\" "
                   "width=\"{}\" height=\"{}\" role=\"img\" aria-label=\"{}\" "
                   "font-family=\"sans-serif\">\n<rect width=\"{}\" height=\"{}\" fill=\"#fff\"/>\n",
                   id.empty() ? "" : " id=\"" + xml_escape(id) + "\"", width, height, width, height,
                   xml_escape(title), width, height);
  }
  void line(double x0, double y0, double x1, double y1, const std::string& color, double w = 1) {
    fmt::format_to(std::back_inserter(s_),
                   "<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"{}\" "
                   "stroke-width=\"{}\"/>\n",
                   x0, y0, x1, y1, color, w);
  }
  void rect(double x, double y, double w, double h, const std::string& fill,
            const std::string& stroke = "") {
    fmt::format_to(std::back_inserter(s_),
                   "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"{}\"{}/>\n",
                   x, y, w, h, fill, stroke.empty() ? "" : " stroke=\"" + stroke + "\"");
  }
  // anchor: start, middle or end; baseline: alphabetic or central.
  void text(double x, double y, const std::string& t, int size, const char* anchor = "start",
            const char* baseline = "alphabetic", const std::string& extra = "") {
    fmt::format_to(std::back_inserter(s_),
                   "<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"{}\" text-anchor=\"{}\" "
                   "dominant-baseline=\"{}\"{}>{}</text>\n",
                   x, y, size, anchor, baseline, extra, xml_escape(t));
  }
  void raw(const std::string& t) { s_ += t; }
  std::string finish() { return s_ + "</svg>\n"; }

 private:
  std::string s_;
};

double to_px(double v, const Axis& ax, double p0, double p1) {
  return p0 + (v - ax.lo) / (ax.hi - ax.lo) * (p1 - p0);
}

// Grid, ticks and tick labels of the y axis.
void y_axis(Svg& svg, const Area& a, const Axis& y) {
  for (double v = y.lo; v <= y.hi + y.step * 1e-6; v += y.step) {
    const double py = to_px(v, y, a.y1, a.y0);
    svg.line(a.x0, py, a.x1, py, kGrid);
    svg.line(a.x0 - 5, py, a.x0, py, kAxis);
    svg.text(a.x0 - 8, py, format_tick(v, y.step), 13, "end", "central");
  }
}

void frame_and_titles(Svg& svg, const Area& a, int width, const std::string& title,
                      const std::string& x_label, const std::string& y_label, int height) {
  svg.rect(a.x0, a.y0, a.x1 - a.x0, a.y1 - a.y0, "none", kAxis);
  svg.text(width / 2.0, 28, title, 17, "middle", "alphabetic", " font-weight=\"bold\"");
  if (!x_label.empty()) svg.text((a.x0 + a.x1) / 2, height - 14, x_label, 14, "middle");
  if (!y_label.empty()) {
    const double cy = (a.y0 + a.y1) / 2;
    svg.text(22, cy, y_label, 14, "middle", "central",
             fmt::format(" transform=\"rotate(-90 22 {:.1f})\"", cy));
  }
}

}  // namespace

std::string xml_escape(const std::string& s) {
  std::string o;
  o.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '&': o += "&amp;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&#39;"; break;
      default: o += c;
    }
  }
  return o;
}

core::Result<std::string> scatter_svg(const ScatterDesc& desc, const std::string& id) {
  if (auto r = check_size(desc.width, desc.height); !r) return r.error();
  Range range;
  if (!scatter_range(desc, &range))
    return core::bad_input("scatter plot \"" + desc.title + "\" has no finite point");
  const Axis ax = scatter_x_axis(range), ay = scatter_y_axis(range);
  const Area a{88, 44, desc.width - 24.0, desc.height - 58.0};
  const auto px = [&](double x) { return to_px(x, ax, a.x0, a.x1); };
  const auto py = [&](double y) { return to_px(y, ay, a.y1, a.y0); };

  Svg svg(desc.width, desc.height, id, desc.title);
  y_axis(svg, a, ay);
  for (double v = ax.lo; v <= ax.hi + ax.step * 1e-6; v += ax.step) {
    svg.line(px(v), a.y0, px(v), a.y1, kGrid);
    svg.line(px(v), a.y1, px(v), a.y1 + 5, kAxis);
    svg.text(px(v), a.y1 + 20, format_tick(v, ax.step), 13, "middle");
  }
  frame_and_titles(svg, a, desc.width, desc.title, desc.x_label, desc.y_label, desc.height);

  for (const Series& s : desc.series) {
    const std::string c = rgb(s.color);
    std::string pts;
    for (const auto& [x, y] : s.points) {
      if (std::isfinite(x) && std::isfinite(y))
        fmt::format_to(std::back_inserter(pts), "{}{:.1f},{:.1f}", pts.empty() ? "" : " ", px(x), py(y));
    }
    if (s.points.size() > 1)
      svg.raw(fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\"/>\n",
                          pts, c));
    for (const auto& [x, y] : s.points) {
      if (!std::isfinite(x) || !std::isfinite(y)) continue;
      svg.rect(px(x) - 4.5, py(y) - 4.5, 9, 9, c, "#000");
      if (s.points.size() == 1) {
        const bool right_half = px(x) > (a.x0 + a.x1) / 2;
        svg.text(px(x) + (right_half ? -9 : 9), py(y) - 8,
                 s.label + " (" + format_value(x) + ", " + format_value(y) + ")", 13,
                 right_half ? "end" : "start");
      }
    }
  }
  // Legend, top right inside the axes: the label, then its swatch.
  double ly = a.y0 + 18;
  for (const Series& s : desc.series) {
    svg.rect(a.x1 - 22, ly - 10, 10, 10, rgb(s.color), "#000");
    svg.text(a.x1 - 28, ly, s.label, 13, "end");
    ly += 18;
  }
  return svg.finish();
}

core::Result<std::string> bar_svg(const BarDesc& desc, const std::string& id) {
  if (auto r = check_size(desc.width, desc.height); !r) return r.error();
  if (desc.bars.empty()) return core::bad_input("bar plot \"" + desc.title + "\" has no bar");
  for (const Bar& b : desc.bars) {
    if (!std::isfinite(b.value))
      return core::bad_input("bar \"" + b.label + "\" is not a finite number");
  }
  const Axis ay = bar_axis(desc);
  const Area a{88, 44, desc.width - 24.0, desc.height - 58.0};
  const auto py = [&](double y) { return to_px(y, ay, a.y1, a.y0); };
  const double slot = (a.x1 - a.x0) / desc.bars.size();
  // No text metrics here: a label is taken as 0.6 em a character, shrunk to 9 px, then staggered.
  size_t longest = 1;
  for (const Bar& b : desc.bars) longest = std::max(longest, b.label.size());
  const auto fits = [&](int size) { return longest * 0.6 * size <= slot - 4; };
  int label_size = 13;
  while (label_size > 9 && !fits(label_size)) --label_size;
  const bool stagger = !fits(label_size);

  Svg svg(desc.width, desc.height, id, desc.title);
  y_axis(svg, a, ay);
  for (size_t i = 0; i < desc.bars.size(); ++i) {
    const Bar& b = desc.bars[i];
    const double cx = a.x0 + slot * (i + 0.5), half = std::max(2.0, slot * 0.3);
    const double y0 = py(0.0), yv = py(b.value);
    svg.rect(cx - half, std::min(y0, yv), 2 * half, std::abs(y0 - yv),
             rgb(kBarPalette[i % kBarPalette.size()]));
    const std::string value = format_value(b.value) + (desc.unit.empty() ? "" : " " + desc.unit);
    svg.text(cx, b.value >= 0 ? yv - 5 : yv + 16, value, 13, "middle");
    svg.text(cx, a.y1 + 20 + (stagger && i % 2 ? 16 : 0), b.label, label_size, "middle");
  }
  svg.line(a.x0, py(0.0), a.x1, py(0.0), kAxis);
  frame_and_titles(svg, a, desc.width, desc.title, "", desc.unit, desc.height);
  return svg.finish();
}

}  // namespace twinlight::plot
