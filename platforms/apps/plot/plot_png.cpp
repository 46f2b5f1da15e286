// plot_png.cpp: the scatter and bar plots of plot_png.hpp, drawn into a float RGB ImageBuf and
// written as 8-bit PNG.
#include "platforms/apps/plot/plot_png.hpp"

#include "platforms/apps/plot/plot_desc.hpp"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace twinlight::plot {
namespace {

namespace IBA = OIIO::ImageBufAlgo;

constexpr float kBlack[3] = {0.0f, 0.0f, 0.0f};
constexpr float kGrid[3] = {0.88f, 0.88f, 0.88f};
constexpr float kAxis[3] = {0.25f, 0.25f, 0.25f};
constexpr float kWhite[3] = {1.0f, 1.0f, 1.0f};

// The plotting area inside the picture's margins, in pixels.
struct Area {
  int x0, y0, x1, y1;  // x0 < x1, y0 (top) < y1 (bottom)
};

core::Status check_common(int width, int height) {
  if (width < 200 || width > 4096 || height < 200 || height > 4096)
    return core::bad_input("plot: size " + std::to_string(width) + "x" + std::to_string(height) +
                           " out of [200, 4096]");
  if (!std::filesystem::exists(kFontPath))
    return core::bad_input(std::string("plot: font ") + kFontPath +
                           " missing (Debian package fonts-dejavu-core)");
  return {};
}

void text(OIIO::ImageBuf& buf, int x, int y, const std::string& s, int size,
          IBA::TextAlignX ax = IBA::TextAlignX::Left,
          IBA::TextAlignY ay = IBA::TextAlignY::Baseline, const float* color = kBlack) {
  IBA::render_text(buf, x, y, s, size, kFontPath, OIIO::cspan<float>(color, 3), ax, ay);
}

// A label reading bottom to top, centred on (cx, cy): drawn on its own white tile, turned.
void vertical_text(OIIO::ImageBuf& buf, int cx, int cy, const std::string& s, int size) {
  const OIIO::ROI r = IBA::text_size(s, size, kFontPath);
  if (!r.defined() || s.empty()) return;
  OIIO::ImageBuf tile(OIIO::ImageSpec(r.width() + 4, r.height() + 4, 3, OIIO::TypeDesc::FLOAT));
  IBA::fill(tile, OIIO::cspan<float>(kWhite, 3));
  text(tile, 2 - r.xbegin, 2 - r.ybegin, s, size);
  OIIO::ImageBuf turned = IBA::rotate270(tile);
  turned.set_origin(0, 0);
  turned.set_full(0, 0, 0, turned.spec().width, turned.spec().height, 1);
  IBA::paste(buf, cx - turned.spec().width / 2, cy - turned.spec().height / 2, 0, 0, turned);
}

void thick_line(OIIO::ImageBuf& buf, int x0, int y0, int x1, int y1, const float* c) {
  const OIIO::cspan<float> col(c, 3);
  IBA::render_line(buf, x0, y0, x1, y1, col);
  IBA::render_line(buf, x0 + 1, y0, x1 + 1, y1, col);
  IBA::render_line(buf, x0, y0 + 1, x1, y1 + 1, col);
}

// Grid, tick labels and the frame of a y axis (the x axis of a bar chart has no ticks).
void draw_y_axis(OIIO::ImageBuf& buf, const Area& a, const Axis& y) {
  for (double v = y.lo; v <= y.hi + y.step * 1e-6; v += y.step) {
    const int py = a.y1 - static_cast<int>(std::lround((v - y.lo) / (y.hi - y.lo) * (a.y1 - a.y0)));
    IBA::render_line(buf, a.x0, py, a.x1, py, OIIO::cspan<float>(kGrid, 3));
    IBA::render_line(buf, a.x0 - 5, py, a.x0, py, OIIO::cspan<float>(kAxis, 3));
    text(buf, a.x0 - 8, py, format_tick(v, y.step), 13, IBA::TextAlignX::Right,
         IBA::TextAlignY::Center);
  }
}

void draw_frame(OIIO::ImageBuf& buf, const Area& a) {
  IBA::render_box(buf, a.x0, a.y0, a.x1, a.y1, OIIO::cspan<float>(kAxis, 3), false);
}

OIIO::ImageBuf blank(int width, int height) {
  OIIO::ImageBuf buf(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::FLOAT));
  IBA::fill(buf, OIIO::cspan<float>(kWhite, 3));
  return buf;
}

core::Status save(OIIO::ImageBuf& buf, const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  buf.set_write_format(OIIO::TypeDesc::UINT8);
  if (!buf.write(path, OIIO::TypeDesc::UINT8, "png"))
    return core::bad_input(path + ": cannot write the plot: " + core::one_line(buf.geterror()));
  return {};
}

}  // namespace

core::Status write_scatter_png(const ScatterDesc& desc, const std::string& path) {
  if (auto r = check_common(desc.width, desc.height); !r) return r;
  Range range;
  if (!scatter_range(desc, &range))
    return core::bad_input(path + ": scatter plot \"" + desc.title + "\" has no finite point");
  const Axis ax = scatter_x_axis(range), ay = scatter_y_axis(range);

  OIIO::ImageBuf buf = blank(desc.width, desc.height);
  const Area a{88, 44, desc.width - 24, desc.height - 58};
  draw_y_axis(buf, a, ay);
  const auto px = [&](double x) {
    return a.x0 + static_cast<int>(std::lround((x - ax.lo) / (ax.hi - ax.lo) * (a.x1 - a.x0)));
  };
  const auto py = [&](double y) {
    return a.y1 - static_cast<int>(std::lround((y - ay.lo) / (ay.hi - ay.lo) * (a.y1 - a.y0)));
  };
  for (double v = ax.lo; v <= ax.hi + ax.step * 1e-6; v += ax.step) {
    IBA::render_line(buf, px(v), a.y0, px(v), a.y1, OIIO::cspan<float>(kGrid, 3));
    IBA::render_line(buf, px(v), a.y1, px(v), a.y1 + 5, OIIO::cspan<float>(kAxis, 3));
    text(buf, px(v), a.y1 + 20, format_tick(v, ax.step), 13, IBA::TextAlignX::Center);
  }
  draw_frame(buf, a);
  text(buf, desc.width / 2, 28, desc.title, 17, IBA::TextAlignX::Center);
  text(buf, (a.x0 + a.x1) / 2, desc.height - 14, desc.x_label, 14, IBA::TextAlignX::Center);
  vertical_text(buf, 18, (a.y0 + a.y1) / 2, desc.y_label, 14);

  for (const Series& s : desc.series) {
    const float* c = s.color.data();
    for (size_t i = 1; i < s.points.size(); ++i) {
      const auto& [x0, y0] = s.points[i - 1];
      const auto& [x1, y1] = s.points[i];
      if (std::isfinite(x0) && std::isfinite(y0) && std::isfinite(x1) && std::isfinite(y1))
        thick_line(buf, px(x0), py(y0), px(x1), py(y1), c);
    }
    for (const auto& [x, y] : s.points) {
      if (!std::isfinite(x) || !std::isfinite(y)) continue;
      IBA::render_box(buf, px(x) - 4, py(y) - 4, px(x) + 4, py(y) + 4, OIIO::cspan<float>(c, 3),
                      true);
      IBA::render_box(buf, px(x) - 4, py(y) - 4, px(x) + 4, py(y) + 4,
                      OIIO::cspan<float>(kBlack, 3));
      if (s.points.size() == 1) {
        const std::string label = s.label + " (" + format_value(x) + ", " + format_value(y) + ")";
        const bool right_half = px(x) > (a.x0 + a.x1) / 2;
        text(buf, px(x) + (right_half ? -9 : 9), py(y) - 8, label, 13,
             right_half ? IBA::TextAlignX::Right : IBA::TextAlignX::Left);
      }
    }
  }
  // Legend, top right inside the axes.
  int ly = a.y0 + 18;
  for (const Series& s : desc.series) {
    const OIIO::ROI r = IBA::text_size(s.label, 13, kFontPath);
    const int lx = a.x1 - 12 - (r.defined() ? r.width() : 0);
    IBA::render_box(buf, lx - 16, ly - 9, lx - 6, ly + 1, OIIO::cspan<float>(s.color.data(), 3),
                    true);
    text(buf, lx, ly, s.label, 13);
    ly += 18;
  }
  return save(buf, path);
}

core::Status write_bar_png(const BarDesc& desc, const std::string& path) {
  if (auto r = check_common(desc.width, desc.height); !r) return r;
  if (desc.bars.empty())
    return core::bad_input(path + ": bar plot \"" + desc.title + "\" has no bar");
  for (const Bar& b : desc.bars) {
    if (!std::isfinite(b.value))
      return core::bad_input(path + ": bar \"" + b.label + "\" is not a finite number");
  }
  const Axis ay = bar_axis(desc);
  OIIO::ImageBuf buf = blank(desc.width, desc.height);
  const Area a{88, 44, desc.width - 24, desc.height - 58};
  draw_y_axis(buf, a, ay);
  const auto py = [&](double y) {
    return a.y1 - static_cast<int>(std::lround((y - ay.lo) / (ay.hi - ay.lo) * (a.y1 - a.y0)));
  };
  const auto& kPalette = kBarPalette;
  const double slot = static_cast<double>(a.x1 - a.x0) / desc.bars.size();
  int label_size = 13;
  for (const Bar& b : desc.bars) {
    while (label_size > 9) {
      const OIIO::ROI r = IBA::text_size(b.label, label_size, kFontPath);
      if (!r.defined() || r.width() <= slot - 4) break;
      --label_size;
    }
  }
  bool stagger = false;
  for (const Bar& b : desc.bars) {
    const OIIO::ROI r = IBA::text_size(b.label, label_size, kFontPath);
    stagger |= r.defined() && r.width() > slot - 4;
  }
  for (size_t i = 0; i < desc.bars.size(); ++i) {
    const Bar& b = desc.bars[i];
    const int cx = a.x0 + static_cast<int>(std::lround(slot * (i + 0.5)));
    const int half = std::max(2, static_cast<int>(slot * 0.3));
    const int y0 = py(0.0), yv = py(b.value);
    IBA::render_box(buf, cx - half, std::min(y0, yv), cx + half, std::max(y0, yv),
                    OIIO::cspan<float>(kPalette[i % kPalette.size()].data(), 3), true);
    const std::string value = format_value(b.value) + (desc.unit.empty() ? "" : " " + desc.unit);
    if (b.value >= 0)
      text(buf, cx, yv - 5, value, 13, IBA::TextAlignX::Center);
    else
      text(buf, cx, yv + 16, value, 13, IBA::TextAlignX::Center);
    // Labels too wide for their slot even at 9 px alternate between two rows.
    text(buf, cx, a.y1 + 20 + (stagger && i % 2 ? 16 : 0), b.label, label_size,
         IBA::TextAlignX::Center);
  }
  IBA::render_line(buf, a.x0, py(0.0), a.x1, py(0.0), OIIO::cspan<float>(kAxis, 3));
  draw_frame(buf, a);
  text(buf, desc.width / 2, 28, desc.title, 17, IBA::TextAlignX::Center);
  if (!desc.unit.empty()) vertical_text(buf, 18, (a.y0 + a.y1) / 2, desc.unit, 14);
  return save(buf, path);
}

}  // namespace twinlight::plot
