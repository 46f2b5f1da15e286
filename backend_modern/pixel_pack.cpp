#include "backend_modern/pixel_pack.hpp"

#include <cstring>

namespace twinlight::modern {

PixelPack::~PixelPack() { d_.gl.DeleteBuffers(1, &buffer_); }

void PixelPack::read(GLuint fbo, int attachment, int w, int h, GLenum format, GLenum type,
                     size_t pixel_bytes, void* out) {
  auto& gl = d_.gl;
  const size_t row = size_t(w) * pixel_bytes, bytes = row * size_t(h);
  if (!buffer_) gl.CreateBuffers(1, &buffer_);
  if (bytes > size_) {
    gl.NamedBufferData(buffer_, GLsizeiptr(bytes), nullptr, GL_STREAM_READ);
    size_ = bytes;
  }
  gl.NamedFramebufferReadBuffer(fbo, GL_COLOR_ATTACHMENT0 + attachment);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.BindBuffer(GL_PIXEL_PACK_BUFFER, buffer_);
  gl.ReadPixels(0, 0, w, h, format, type, nullptr);
  gl.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  const auto* src = static_cast<const unsigned char*>(
      gl.MapNamedBufferRange(buffer_, 0, GLsizeiptr(bytes), GL_MAP_READ_BIT));
  if (!src) return;  // the GL error reaches the frame's check
  auto* dst = static_cast<unsigned char*>(out);
  for (int y = 0; y < h; ++y) std::memcpy(dst + size_t(h - 1 - y) * row, src + size_t(y) * row, row);
  gl.UnmapNamedBuffer(buffer_);
}

}  // namespace twinlight::modern
