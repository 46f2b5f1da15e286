#include "core/scene_io/image_io.hpp"

#include <OpenImageIO/imageio.h>

namespace twinlight::core {
namespace {

Status write_image(const std::string& path, const OIIO::ImageSpec& spec, const void* data) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) return bad_input(path + ": cannot write: " + OIIO::geterror());
  if (!out->open(path, spec) || !out->write_image(spec.format, data)) {
    return bad_input(path + ": cannot write: " + out->geterror());
  }
  out->close();
  return {};
}

}  // namespace

Status write_png_rgba8(const std::string& path, int width, int height,
                             const std::vector<uint8_t>& rgba) {
  OIIO::ImageSpec spec(width, height, 4, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:ColorSpace", "sRGB");
  return write_image(path, spec, rgba.data());
}

Status write_exr(const std::string& path, int width, int height, const Aov& aov) {
  OIIO::ImageSpec spec(width, height, aov.channels, OIIO::TypeDesc::FLOAT);
  if (aov.channels == 1) spec.channelnames = {"Y"};
  spec.attribute("oiio:ColorSpace", "Linear");
  spec.attribute("compression", "zip");
  return write_image(path, spec, aov.data.data());
}

Result<Aov> read_image_float(const std::string& path, int* width, int* height) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return bad_input(path + ": cannot read: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  Aov aov;
  aov.channels = spec.nchannels;
  aov.data.resize(static_cast<size_t>(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, aov.data.data())) {
    return bad_input(path + ": cannot read: " + in->geterror());
  }
  *width = spec.width;
  *height = spec.height;
  return aov;
}

}  // namespace twinlight::core
