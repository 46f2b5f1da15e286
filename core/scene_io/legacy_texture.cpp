#include "core/scene_io/legacy_texture.hpp"

#include <algorithm>
#include <cmath>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "core/sh/tone_map.hpp"

namespace twinlight::core {

Texture legacy_texture(const Texture& srgb, int max_side) {
  const int w = srgb.width, h = srgb.height;
  OIIO::ImageBuf linear(OIIO::ImageSpec(w, h, 4, OIIO::TypeDesc::FLOAT));
  std::vector<float> px(size_t(w) * h * 4);
  for (size_t i = 0; i < px.size(); ++i) {
    const float v = srgb.rgba[i] / 255.0f;
    px[i] = (i % 4 == 3) ? v : srgb_eotf(v);
  }
  linear.set_pixels(linear.roi(), OIIO::TypeDesc::FLOAT, px.data());
  const int side = std::max(w, h);
  if (side > max_side) {
    const double s = double(max_side) / side;
    const int nw = std::max(1, int(std::lround(w * s))), nh = std::max(1, int(std::lround(h * s)));
    linear = OIIO::ImageBufAlgo::resize(linear, "", 0.0f, OIIO::ROI(0, nw, 0, nh, 0, 1, 0, 4));
  }
  Texture out;
  out.name = srgb.name;
  out.width = linear.spec().width;
  out.height = linear.spec().height;
  px.resize(size_t(out.width) * out.height * 4);
  linear.get_pixels(linear.roi(), OIIO::TypeDesc::FLOAT, px.data());
  out.rgba.resize(px.size());
  for (size_t i = 0; i < px.size(); ++i) {
    out.rgba[i] = uint8_t(std::lround(std::clamp(px[i], 0.0f, 1.0f) * 255.0f));
  }
  return out;
}

}  // namespace twinlight::core
