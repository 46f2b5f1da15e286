// image_compare.hpp: the consistency metric of docs/consistency.md. Two AOVs are compared with
// OpenImageIO's ImageBufAlgo::compare over the pixels of a mask only; masked-out pixels are set
// equal in both images, so OIIO's RMS over the whole image is rescaled by N / N_mask to the RMS
// over the mask. PSNR = 20 log10(peak / rms) with peak = the reference's largest value over the
// mask (floored at 1e-6), the usual MAX_I of the definition.
#pragma once

#include <cstdint>
#include <vector>

#include "core/base/frame.hpp"

namespace twinlight::core {

struct CompareStats {
  size_t pixels = 0;  // in the mask
  double rms = 0.0;
  double psnr_db = 0.0;  // +inf when identical
  double max_error = 0.0;
  double mean_error = 0.0;
  double peak = 0.0;
};

CompareStats compare_masked(const Aov& reference, const Aov& test, int width, int height,
                            const std::vector<uint8_t>& mask);

}  // namespace twinlight::core
