#include "core/reference/image_compare.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

namespace twinlight::core {
namespace {

OIIO::ImageBuf masked_buffer(const Aov& aov, int width, int height,
                             const std::vector<uint8_t>& mask) {
  OIIO::ImageSpec spec(width, height, aov.channels, OIIO::TypeDesc::FLOAT);
  std::vector<float> data = aov.data;
  for (size_t p = 0; p < mask.size(); ++p) {
    if (!mask[p]) std::fill_n(data.begin() + p * aov.channels, aov.channels, 0.0f);
  }
  OIIO::ImageBuf buf(spec);
  buf.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, data.data());
  return buf;
}

}  // namespace

CompareStats compare_masked(const Aov& reference, const Aov& test, int width, int height,
                            const std::vector<uint8_t>& mask) {
  CompareStats s;
  s.pixels = static_cast<size_t>(std::count(mask.begin(), mask.end(), uint8_t{1}));
  if (s.pixels == 0 || reference.channels != test.channels) return s;
  const OIIO::ImageBuf a = masked_buffer(reference, width, height, mask);
  const OIIO::ImageBuf b = masked_buffer(test, width, height, mask);
  const auto r = OIIO::ImageBufAlgo::compare(a, b, 1e30f, 1e30f);
  const double scale = double(mask.size()) / double(s.pixels);
  s.rms = r.rms_error * std::sqrt(scale);
  s.mean_error = r.meanerror * scale;
  s.max_error = r.maxerror;
  for (size_t p = 0; p < mask.size(); ++p) {
    if (!mask[p]) continue;
    for (int c = 0; c < reference.channels; ++c) {
      s.peak = std::max(s.peak, double(reference.data[p * reference.channels + c]));
    }
  }
  s.peak = std::max(s.peak, 1e-6);
  s.psnr_db =
      s.rms > 0.0 ? 20.0 * std::log10(s.peak / s.rms) : std::numeric_limits<double>::infinity();
  return s;
}

}  // namespace twinlight::core
