// contact_sheet.cpp: thumbnails of frames in a labelled grid (contact_sheet.hpp).
#include "platforms/apps/demo/contact_sheet.hpp"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "platforms/apps/plot/plot_png.hpp"

namespace twinlight::demo {

core::Status write_contact_sheet(const std::vector<core::Frame>& frames,
                                       const std::vector<int>& labels, const ContactSheetDesc& desc,
                                       const std::string& path) {
  namespace IBA = OIIO::ImageBufAlgo;
  if (frames.empty()) return core::bad_input(path + ": a contact sheet needs at least one frame");
  const int n = static_cast<int>(frames.size());
  const int cols = desc.columns > 0 ? desc.columns : static_cast<int>(std::ceil(std::sqrt(n)));
  const int rows = (n + cols - 1) / cols;
  const int tw = desc.thumb_width;
  const int th = std::max(1, tw * frames[0].height / std::max(1, frames[0].width));
  const int label_h = 18;
  const int sw = cols * tw + (cols + 1) * desc.gap;
  const int sh = rows * (th + label_h) + (rows + 1) * desc.gap;
  OIIO::ImageBuf sheet(OIIO::ImageSpec(sw, sh, 3, OIIO::TypeDesc::UINT8));
  const float bg[3] = {0.12f, 0.12f, 0.12f}, fg[3] = {0.9f, 0.9f, 0.9f};
  IBA::fill(sheet, bg);
  const bool font = std::filesystem::exists(plot::kFontPath);
  for (int i = 0; i < n; ++i) {
    const core::Frame& f = frames[i];
    OIIO::ImageSpec spec(f.width, f.height, 4, OIIO::TypeDesc::UINT8);
    OIIO::ImageBuf src(spec, const_cast<uint8_t*>(f.color.data()));
    OIIO::ImageBuf rgb = IBA::channels(src, 3, {0, 1, 2});
    OIIO::ImageBuf thumb = IBA::resize(rgb, "", 0.0f, OIIO::ROI(0, tw, 0, th, 0, 1, 0, 3), 1);
    const int x = desc.gap + (i % cols) * (tw + desc.gap);
    const int y = desc.gap + (i / cols) * (th + label_h + desc.gap);
    IBA::paste(sheet, x, y, 0, 0, thumb);
    if (font)
      IBA::render_text(
          sheet, x + 2, y + th + 14,
          "frame " + std::to_string(i < static_cast<int>(labels.size()) ? labels[i] : i), 12,
          plot::kFontPath, fg);
  }
  std::error_code ec;
  const auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  if (!sheet.write(path))
    return core::bad_input(path +
                           ": cannot write the contact sheet: " + core::one_line(sheet.geterror()));
  return {};
}

}  // namespace twinlight::demo
