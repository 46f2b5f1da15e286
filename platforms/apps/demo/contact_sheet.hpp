// contact_sheet.hpp: the headless demo's frames on one PNG, a grid of thumbnails each labelled
// with its frame number (OpenImageIO: resize, paste, render_text). Deterministic: the same frames
// give the same bytes.
#pragma once

#include <string>
#include <vector>

#include "core/base/error.hpp"
#include "core/base/frame.hpp"

namespace twinlight::demo {

struct ContactSheetDesc {
  int thumb_width = 160;  // thumbnails keep the frames' aspect
  int columns = 0;        // 0: ceil(sqrt(n))
  int gap = 4;
};

// labels[i] is printed under frame i ("frame N" when labels is shorter).
core::Status write_contact_sheet(const std::vector<core::Frame>& frames,
                                       const std::vector<int>& labels, const ContactSheetDesc& desc,
                                       const std::string& path);

}  // namespace twinlight::demo
