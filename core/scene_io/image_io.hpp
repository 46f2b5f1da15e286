// image_io.hpp: frames to files through OpenImageIO: PNG for colour, EXR (float) for AOVs.
// Buffers are row 0 = top, as OpenImageIO and docs/aovs.md both want.
#pragma once

#include <string>

#include "core/base/error.hpp"
#include "core/base/frame.hpp"

namespace twinlight::core {

Status write_png_rgba8(const std::string& path, int width, int height,
                             const std::vector<uint8_t>& rgba);
Status write_exr(const std::string& path, int width, int height, const Aov& aov);
// Reads any image OpenImageIO knows as float channels (used by tests and the report).
Result<Aov> read_image_float(const std::string& path, int* width, int* height);

}  // namespace twinlight::core
