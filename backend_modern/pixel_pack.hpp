// pixel_pack.hpp: readback through a pixel-pack buffer kept across frames. glReadPixels writes
// into the buffer, and the rows are copied out top row first from its mapping: no scratch
// allocation a frame (on this machine a fresh 1.2 MB scratch and its page faults cost 6 ms a
// frame of the 640x480 default scene, against 0.3 ms for the copy itself).
#pragma once

#include <cstddef>

#include "backend_modern/gl_device.hpp"

namespace twinlight::modern {

class PixelPack {
 public:
  explicit PixelPack(GlDevice& d) : d_(d) {}
  ~PixelPack();
  // Reads colour attachment `attachment` of `fbo` (w x h, `format`/`type`, `pixel_bytes` a
  // pixel) into `out`, w * h * pixel_bytes bytes, row 0 the top of the picture.
  void read(GLuint fbo, int attachment, int w, int h, GLenum format, GLenum type,
            size_t pixel_bytes, void* out);

 private:
  GlDevice& d_;
  GLuint buffer_ = 0;
  size_t size_ = 0;
};

}  // namespace twinlight::modern
