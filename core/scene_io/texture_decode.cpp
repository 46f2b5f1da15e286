#include "core/scene_io/texture_decode.hpp"
#include "core/base/error.hpp"

#include <string_view>
#include <utility>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

namespace twinlight::core {
namespace {

// glTF 2.0 allows PNG and JPEG; the bytes say which, whatever the mimeType claims.
const char* format_of(std::span<const uint8_t> b) {
  static constexpr uint8_t kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (b.size() >= 8 && std::equal(kPng, kPng + 8, b.begin())) return "png";
  if (b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF) return "jpeg";
  return nullptr;
}

// A PNG's chunks (length, type, data, CRC) must all lie inside the bytes and end with IEND. Checked
// here because OpenImageIO 2.4's PNG reader leaks a string (it longjmps past it) when libpng reads
// past the end of a cut-short file; with whole chunks libpng never does.
std::string png_structure_problem(std::span<const uint8_t> b) {
  size_t at = 8;
  while (true) {
    if (b.size() - at < 12) return "its PNG chunks are cut short at byte " + std::to_string(at);
    const uint32_t length = (uint32_t{b[at]} << 24) | (uint32_t{b[at + 1]} << 16) |
                            (uint32_t{b[at + 2]} << 8) | uint32_t{b[at + 3]};
    const bool iend = b[at + 4] == 'I' && b[at + 5] == 'E' && b[at + 6] == 'N' && b[at + 7] == 'D';
    if (length > b.size() - at - 12) {
      return "its PNG chunk at byte " + std::to_string(at) + " overruns the data";
    }
    at += 12 + static_cast<size_t>(length);
    if (iend) return "";
  }
}

// The size its IHDR chunk (the first, 13 bytes) declares, or {0, 0} when there is none. Read here
// so that a size past the limit is refused in our words: libpng prints its own "Invalid IHDR
// data" to stderr for sizes past its limits, before OpenImageIO's open returns.
std::pair<uint32_t, uint32_t> png_declared_size(std::span<const uint8_t> b) {
  auto be32 = [&](size_t at) {
    return (uint32_t{b[at]} << 24) | (uint32_t{b[at + 1]} << 16) | (uint32_t{b[at + 2]} << 8) |
           uint32_t{b[at + 3]};
  };
  if (b.size() < 24 || be32(8) != 13 || b[12] != 'I' || b[13] != 'H' || b[14] != 'D' || b[15] != 'R')
    return {0, 0};
  return {be32(16), be32(20)};
}

}  // namespace

Result<Texture> decode_texture(std::span<const uint8_t> encoded, const std::string& name,
                               int max_side, uint64_t* budget_bytes) {
  const char* format = format_of(encoded);
  if (!format) return bad_input(name + ": not a PNG or JPEG image");
  if (format == std::string_view("png")) {
    const std::string problem = png_structure_problem(encoded);
    if (!problem.empty()) return bad_input(name + ": cannot decode: " + problem);
    const auto [w, h] = png_declared_size(encoded);
    if (w > uint32_t(max_side) || h > uint32_t(max_side)) {
      return bad_input(name + ": " + std::to_string(w) + "x" + std::to_string(h) +
                       " is over the limit of " + std::to_string(max_side) + " a side");
    }
  }
  OIIO::Filesystem::IOMemReader proxy(encoded.data(), encoded.size());
  auto in = OIIO::ImageInput::create(format, false, nullptr, &proxy);
  if (!in) return bad_input(name + ": no " + format + " reader: " + one_line(OIIO::geterror()));
  if (!in->set_ioproxy(&proxy))
    return bad_input(name + ": the " + format + " reader cannot read memory");
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // keep the stored colour, not premultiplied
  OIIO::ImageSpec spec;
  // The reader's own message is not asked for (ImageInput::geterror): OpenImageIO 2.4 keeps a
  // per-thread copy of it that LeakSanitizer reports. The cause is one of these two.
  if (!in->open(std::string("memory.") + format, spec, config)) {
    return bad_input(name + ": cannot decode: its " + format + " header is invalid or cut short");
  }
  if (spec.width < 1 || spec.height < 1 || spec.width > max_side || spec.height > max_side) {
    return bad_input(name + ": " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                     " is over the limit of " + std::to_string(max_side) + " a side");
  }
  if (spec.nchannels < 1 || spec.nchannels > 4) {
    return bad_input(name + ": " + std::to_string(spec.nchannels) + " channels");
  }
  const uint64_t bytes = static_cast<uint64_t>(spec.width) * spec.height * 4;
  if (bytes > *budget_bytes) {
    return bad_input(name + ": decoding " + std::to_string(spec.width) + "x" +
                     std::to_string(spec.height) + " would take the textures over their cap of " +
                     std::to_string(kMaxTextureBytes >> 20) + " MiB");
  }
  const int nc = spec.nchannels;
  std::vector<uint8_t> pixels(static_cast<size_t>(spec.width) * spec.height * nc);
  if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::UINT8, pixels.data())) {
    return bad_input(name + ": cannot decode: its " + format + " data is invalid or cut short");
  }
  in->close();
  Texture t;
  t.name = name;
  t.width = spec.width;
  t.height = spec.height;
  t.rgba.resize(bytes);
  const size_t n = static_cast<size_t>(spec.width) * spec.height;
  for (size_t i = 0; i < n; ++i) {
    const uint8_t* p = &pixels[i * nc];
    uint8_t* q = &t.rgba[i * 4];
    const bool grey = nc <= 2;
    q[0] = p[0];
    q[1] = grey ? p[0] : p[1];
    q[2] = grey ? p[0] : p[2];
    q[3] = nc == 2 ? p[1] : nc == 4 ? p[3] : 255;
  }
  *budget_bytes -= bytes;
  return t;
}

}  // namespace twinlight::core
